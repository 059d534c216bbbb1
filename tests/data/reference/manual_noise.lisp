;; :randomize-time with the manual module (seeded): feature preparation, Fitts's-law times of
;; pecks and cursor moves, with production times varied too (:vpft); :cursor-noise moves the
;; cursor's end point; :incremental-mouse-moves sends the cursor's way to the mouse in steps.
(clear-all)
(define-model manual-noise
  (sgp :seed (21 3) :randomize-time t :vpft t :cursor-noise t :incremental-mouse-moves 0.1
       :v t :trace-detail high)
  (chunk-type place screen-x screen-y distance width height)
  (chunk-type task step)
  (add-dm (p1 isa place screen-x 400 screen-y 300 distance 1080 width 30 height 20)
          (g isa task step 1))
  (goal-focus g)
  (p key =goal> step 1 ?manual> state free ==> +manual> cmd press-key key "y" =goal> step 2)
  (p key2 =goal> step 2 ?manual> state free ==> +manual> cmd press-key key "u" =goal> step 3)
  (p to-mouse =goal> step 3 ?manual> state free ==> +manual> cmd hand-to-mouse =goal> step 4)
  (p move =goal> step 4 ?manual> state free ==> +manual> cmd move-cursor loc p1 =goal> step 5)
  (p click =goal> step 5 ?manual> state free ==> +manual> cmd click-mouse -goal>))
(install-device '("motor" "keyboard"))
(install-device '("motor" "cursor" "mouse"))
