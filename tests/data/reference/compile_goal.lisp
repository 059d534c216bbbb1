;; Production compilation's other outcomes, with :pct: a composition equal to one of the
;; model's own productions, productions not valid for compilation (!bind!, a slot modifier),
;; a pair further apart than :tt, a buffer the second production clears, a production that
;; cannot come first (!stop!), and a goal-style composition with a request.
(clear-all)
(define-model compile-goal
  (sgp :esc t :ul t :epl t :pct t :tt 0.12 :lf 0.01 :rt -3 :v t)
  (chunk-type task state n)
  (add-dm (a isa chunk) (b isa chunk) (c isa chunk) (d isa chunk) (e isa chunk) (f isa chunk)
          (h isa chunk) (i isa chunk) (wait isa chunk)
          (g isa task state a n 2))
  (goal-focus g)

  (p step-a
     =goal> isa task state a
     ==>
     =goal> state b)

  (p step-b
     =goal> isa task state b
     ==>
     =goal> state c)

  (p skip-ab
     =goal> isa task state a
     ==>
     =goal> state c)

  (p step-c
     =goal> isa task state c n =n
     ==>
     !bind! =m (- =n 1)
     =goal> state d n =m)

  (p step-d
     =goal> isa task state d
     > n 0
     ==>
     =goal> state a)

  (p step-d-done
     =goal> isa task state d n 0
     ==>
     =goal> state e)

  (p retrieve-e
     =goal> isa task state e
     ==>
     +retrieval> isa task state f
     =goal> state wait)

  (p failed
     =goal> isa task state wait
     ?retrieval> buffer failure
     ==>
     =goal> state h)

  (p end
     =goal> isa task state h
     ==>
     =goal> state i)

  (p halt
     =goal> isa task state i
     ==>
     -goal>
     !stop!)

  (spp skip-ab :u -10))
