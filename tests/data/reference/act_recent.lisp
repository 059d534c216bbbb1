;; The activation trace (:act t) with :recently-retrieved nil and t: the chunks set aside, then
;; only the recently retrieved chunk considered (and a - test among them).
(clear-all)
(define-model act-recent
  (sgp :seed (2 3) :esc t :ans 0.3 :rt 0.5 :v t :act t)
  (chunk-type fact item colour size)
  (chunk-type note item)
  (chunk-type probe state)
  (define-chunks (apple) (lime) (plum) (big) (small) (one) (two) (three) (done))
  (add-dm
   (f1 isa fact item apple colour red size big)
   (f2 isa fact item lime colour green size small)
   (f3 isa fact item plum colour red size small)
   (n1 isa note item apple)
   (g isa probe state one))
  (set-base-levels (f1 1.5) (f3 1.2))
  (goal-focus g)

  (p first
     =goal> isa probe state one
     ==>
     +retrieval> isa fact colour red
     =goal> state two)

  (p second
     =goal> isa probe state two
     =retrieval> isa fact item =i
     ==>
     !output! (found =i)
     +retrieval> isa fact colour red :recently-retrieved nil
     =goal> state three)

  (p third
     =goal> isa probe state three
     =retrieval> isa fact item =i
     ==>
     !output! (then =i)
     +retrieval> isa fact :recently-retrieved t
     =goal> state done)

  (p none
     =goal> isa probe state three
     ?retrieval> buffer failure
     ==>
     !output! (none)
     +retrieval> isa fact - colour green :recently-retrieved t
     =goal> state done))
