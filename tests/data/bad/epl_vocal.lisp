(define-model m
  (sgp :epl t :pct t)
  (p say
     =goal> state start
     ==>
     +vocal> cmd speak string "one"
     =goal> state said))
