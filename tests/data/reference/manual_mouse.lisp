;; The mouse: hand-to-mouse from the keyboard, move-cursor to location chunks of the goal
;; (screen-x/screen-y, Fitts's law on their width), a second move of similar direction and
;; distance re-using features, click-mouse, a move to the cursor's own position (aborted),
;; hand-to-home back to the keyboard.
(clear-all)
(define-model manual-mouse
  (sgp :v t :trace-detail high)
  (chunk-type place screen-x screen-y distance width height)
  (chunk-type task step first second)
  (add-dm (p1 isa place screen-x 100 screen-y 50 distance 1080 width 20 height 10)
          (p2 isa place screen-x 300 screen-y 150 distance 1080 width 40 height 40)
          (p3 isa place screen-x 320 screen-y 160 distance 1080)
          (g isa task step 1 first p1 second p2))
  (goal-focus g)
  (install-device '("motor" "keyboard"))
  (install-device '("motor" "cursor" "mouse"))
  (p to-mouse =goal> step 1 ?manual> state free ==> +manual> cmd hand-to-mouse =goal> step 2)
  (p move1 =goal> step 2 first =l ?manual> state free ==> +manual> cmd move-cursor loc =l =goal> step 3)
  (p click1 =goal> step 3 ?manual> state free ==> +manual> cmd click-mouse =goal> step 4)
  (p move2 =goal> step 4 second =l ?manual> state free ==> +manual> cmd move-cursor loc =l =goal> step 5)
  (p move3 =goal> step 5 ?manual> state free ==> +manual> cmd move-cursor loc p3 =goal> step 6)
  (p again =goal> step 6 ?manual> state free ==> +manual> cmd move-cursor loc p3 =goal> step 7)
  (p click2 =goal> step 7 ?manual> state free ==> +manual> cmd click-mouse =goal> step 8)
  (p home =goal> step 8 ?manual> state free ==> +manual> cmd hand-to-home =goal> step 9)
  (p key =goal> step 9 ?manual> state free ==> +manual> cmd press-key key "f" -goal>))
