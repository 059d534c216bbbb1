(define-model m
  (sgp :epl t)
  (p count
     =goal> n =n
     ==>
     !safe-bind! =m (+ =n 1)
     =goal> n =m))
