;; :cst, the conflict-set trace: each matching production printed instantiated, with its
;; utility (noise included, seeded) and :u; requests, queries, modifiers, strings, !bind!,
;; !eval!, !output!, a chunk request and a clear.
(clear-all)
(define-model conflict-set
  (sgp :esc t :cst t :egs 0.5 :seed (7 0) :trace-detail high)
  (chunk-type item word n)
  (chunk-type task state word)
  (add-dm (start isa chunk) (next isa chunk) (done isa chunk)
          (w1 isa item word "hello" n 1) (g isa task state start))
  (goal-focus g)
  (p ask
     =goal> isa task state start
     ?retrieval> state free buffer empty
   ==>
     !bind! =x (+ 1 2)
     =goal> state next
     +retrieval> isa item word "hello" - n 3)
  (p ask-too
     =goal> isa task state start
   ==>
     =goal> state next
     +retrieval> w1)
  (p got
     =goal> isa task state next
     =retrieval> word =w < n 2
   ==>
     !eval! (format nil "~a" =w)
     !output! (got =w)
     =goal> state done word =w
     -retrieval>)
  (spp ask-too :u 0.5))
