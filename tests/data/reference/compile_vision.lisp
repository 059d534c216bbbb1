;; Production compilation of the perceptual style with the visual and visual-location buffers:
;; a loop that finds an unattended word, attends it and reads it, composed as it repeats.
(clear-all)
(define-model compile-vision
  (sgp :v t :trace-detail medium :esc t :epl t :pct t :ul t :egs 0.1 :seed (5 0))
  (chunk-type goal state)
  (define-chunks (find) (attend) (read))
  (add-dm (g isa goal state find))
  (goal-focus g)
  (add-visicon-features '(isa (visual-location text) screen-x 10 screen-y 10 value (text "one"))
                        '(isa (visual-location text) screen-x 60 screen-y 10 value (text "two"))
                        '(isa (visual-location text) screen-x 110 screen-y 10 value (text "three"))
                        '(isa (visual-location text) screen-x 160 screen-y 10 value (text "four"))
                        '(isa (visual-location text) screen-x 210 screen-y 10 value (text "five")))
  (p find
     =goal> state find
     ==>
     +visual-location> :attended nil screen-x lowest
     =goal> state attend)
  (p attend
     =goal> state attend
     =visual-location>
     ?visual> state free
     ==>
     +visual> cmd move-attention screen-pos =visual-location
     =goal> state read)
  (p read
     =goal> state read
     =visual> value =word
     ==>
     !output! (=word)
     =goal> state find)
  (spp read :reward 1))
