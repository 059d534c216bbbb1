;; A module's command called among the model's commands (install-device in define-model, as the
;; tutorial's 1hit-blackjack model does) and a manual request written with isa press-key.
(clear-all)
(define-model model-calls
  (sgp :trace-detail high)
  (install-device '("motor" "keyboard"))
  (chunk-type step n)
  (add-dm (g isa step n 0))
  (goal-focus g)
  (p press
     =goal> isa step n 0
     ?manual> state free
   ==>
     =goal> n 1
     +manual> isa press-key key "a")
  (p done
     =goal> isa step n 1
     ?manual> state free
   ==>
     -goal>))
