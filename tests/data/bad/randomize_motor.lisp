(define-model m
  (sgp :randomize-time t :vpft t)
  (p reach
     ?motor> state free
     ==>
     +motor> cmd check verb give object cup arm right))
