;; Vision: requests in the isa style (isa move-attention, isa set-visloc-default): the chunk-type supplies the command.
(clear-all)
(define-model isa-style
  (sgp :v t :trace-detail high)
  (chunk-type goal state)
  (define-chunks (attend) (stop))
  (add-dm (g isa goal state attend))
  (goal-focus g)
  (add-visicon-features '(isa (visual-location text) screen-x 10 screen-y 10 value (text "a")))
  (p attend
     =goal> state attend
     =visual-location>
     ?visual> state free
     ==>
     +visual> isa move-attention screen-pos =visual-location
     =goal> state stop)
  (p stop
     =goal> state stop
     =visual> value =v
     ==>
     !output! (=v)
     +visual-location> isa set-visloc-default kind text
     -goal>))
