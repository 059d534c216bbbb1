;; Production compilation's edge cases: an indirect request (+retrieval> =chunk), the
;; retrieval buffer's variable in a production's actions, a retrieval modified and left in the
;; buffer for a later production.
(clear-all)
(define-model compile-edges
  (sgp :esc t :ul t :epl t :pct t :lf 0.05 :v t)
  (chunk-type task state item)
  (chunk-type fact name link)
  (add-dm (s1 isa chunk) (s2 isa chunk) (s3 isa chunk) (s4 isa chunk) (s5 isa chunk) (s6 isa chunk)
          (f1 isa fact name f1 link f2) (f2 isa fact name f2 link f1)
          (g isa task state s1 item f1))
  (goal-focus g)

  (p fetch
     =goal> isa task state s1 item =i
     ==>
     +retrieval> =i
     =goal> state s2)

  (p look
     =goal> isa task state s2
     =retrieval> isa fact link =l
     ==>
     +retrieval> isa fact name =l
     =goal> state s3 item =retrieval)

  (p check
     =goal> isa task state s3
     =retrieval> isa fact link =l
     ==>
     =retrieval>
     =goal> state s4 item =l)

  (p again
     =goal> isa task state s4
     =retrieval> isa fact name =n
     ==>
     =goal> state s5 item =retrieval)

  (p last
     =goal> isa task state s5
     ==>
     =goal> state s6))
