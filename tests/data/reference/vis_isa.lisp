;; Vision requests written with ACT-R 7's request chunk-types: isa visual-location, isa
;; move-attention (its cmd the chunk-type's default), as the tutorial's models write them.
(clear-all)
(define-model vis-isa
  (sgp :trace-detail high)
  (add-visicon-features '(isa (visual-location text) screen-x 40 screen-y 50 value (text "a"))
                        '(isa (visual-location text) screen-x 90 screen-y 50 value (text "b")))
  (chunk-type task state)
  (add-dm (find isa chunk) (attend isa chunk) (done isa chunk) (g isa task state find))
  (goal-focus g)
  (p find
     =goal> isa task state find
   ==>
     +visual-location> isa visual-location :attended nil screen-x highest
     =goal> state attend)
  (p attend
     =goal> isa task state attend
     =visual-location>
     ?visual> state free
   ==>
     +visual> isa move-attention screen-pos =visual-location
     =goal> state done)
  (p done
     =goal> isa task state done
     =visual> value =v
   ==>
     !output! (=v)
     -goal>))
