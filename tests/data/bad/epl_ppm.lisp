(define-model m
  (sgp :epl t :ppm 1)
  (chunk-type task n)
  (p count
     =goal> n =n
     ==>
     =goal> n 1))
