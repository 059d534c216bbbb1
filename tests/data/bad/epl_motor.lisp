(define-model m
  (sgp :epl t :pct t)
  (p reach
     =goal> state start
     ?motor> state free
     ==>
     +motor> cmd check verb give object cup arm right
     =goal> state reached))
