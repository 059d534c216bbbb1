;; Production compilation of !safe-eval! and !safe-bind! (ACT-R composes them; !eval! and !bind!
;; it does not): the first production's !safe-bind! action becomes its value, the second's
;; !safe-eval! conditions and actions carry over, two !safe-bind! conditions computing the same
;; are one, the first's !safe-eval! actions come along, and the new productions fire.
(clear-all)
(define-model compile-safe
  (sgp :esc t :epl t :pct t :v t :ul t)
  (chunk-type task state n m k)
  (define-chunks (a) (b) (c) (d))
  (add-dm (g isa task state a n 2 k 0))
  (goal-focus g)

  (p step-a
     =goal> isa task state a n =n
     ==>
     !safe-bind! =m (+ =n 1)
     =goal> state b m =m)

  (p step-b
     =goal> isa task state b m =m
     !safe-eval! (> =m 2)
     ==>
     !safe-eval! (list =m)
     !output! (m is =m)
     =goal> state c)

  (p step-c
     =goal> isa task state c n =n k =k
     !safe-bind! =j (* =n 2)
     ==>
     !safe-eval! (list =j)
     =goal> state d k =j)

  (p step-d
     =goal> isa task state d n =n k =k
     !safe-bind! =i (* =n 2)
     !safe-eval! (< =k 20)
     ==>
     !output! (again =i)
     =goal> state a n =i)

  (p finish
     =goal> isa task state d k =k
     !safe-eval! (>= =k 20)
     ==>
     !output! (done =k)
     -goal>))
