(define-model m
  (sgp :epl t :pct t)
  (p note
     =goal> state start
     ==>
     +imaginal> item 1
     =goal> state noted))
