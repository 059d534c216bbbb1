;; Partial matching of productions (:ppm): a condition's constant and a bound variable's value
;; matched by similarity, the mismatch penalty (:ppm times the similarities) in the utility.
(clear-all)
(define-model ppm
  (sgp :v t :trace-detail high :ppm 2 :cst t :esc t)
  (chunk-type task state size want)
  (define-chunks (small) (medium) (large) (start) (next) (done))
  (add-dm (g isa task state start size medium want large))
  (set-similarities (small medium -0.3) (medium large -0.2) (small large -0.8))
  (goal-focus g)

  (p take-small
     =goal> isa task state start size small
     ==>
     =goal> state next)

  (p take-large
     =goal> isa task state start size large
     ==>
     =goal> state next)

  (p wanted
     =goal> isa task state next size =s want =s
     ==>
     !output! (wanted =s)
     =goal> state done))
