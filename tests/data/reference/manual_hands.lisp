;; Where the hands are: set-hand-location-fct, start-hand-at-key and start-hand-at-mouse from the
;; model file, press-key with a hand away from its home row (Lisp's warning) and with a hand
;; on the mouse (ignored), point-hand-at-key with standard offsets, a peck that leaves its
;; finger moved, hand-to-home when the hand is home already, click-mouse and move-cursor with
;; the hand on the keyboard, and a prepared peck executed twice.
(clear-all)
(define-model manual-hands
  (sgp :v t :trace-detail high)
  (chunk-type place screen-x screen-y distance)
  (chunk-type task step)
  (add-dm (spot isa place screen-x 50 screen-y 60 distance 1080) (g isa task step 1))
  (goal-focus g)
  (install-device '("motor" "keyboard"))
  (install-device '("motor" "cursor" "mouse"))
  (p away =goal> step 1 ?manual> state free ==> +manual> cmd press-key key "f" =goal> step 2)
  (p on-mouse =goal> step 2 ?manual> state free ==> +manual> cmd press-key key "j" =goal> step 3)
  (p click =goal> step 3 ?manual> state free ==> +manual> cmd click-mouse =goal> step 4)
  (p to-key =goal> step 4 ?manual> state free ==> +manual> cmd point-hand-at-key hand right to-key "u" offsets standard =goal> step 5)
  (p at-u =goal> step 5 ?manual> state free ==> +manual> cmd press-key key "j" =goal> step 6)
  (p peck =goal> step 6 ?manual> state free ==> +manual> cmd peck hand left finger index r 1 theta 0 =goal> step 7)
  (p left-home =goal> step 7 ?manual> state free ==> +manual> cmd hand-to-home hand left =goal> step 8)
  (p left-again =goal> step 8 ?manual> state free ==> +manual> cmd hand-to-home hand left =goal> step 9)
  (p cursor =goal> step 9 ?manual> state free ==> +manual> cmd move-cursor loc spot =goal> step 10)
  (p prep =goal> step 10 ?manual> state free ==> +manual> cmd prepare style peck hand right finger ring r 1 theta -1.57 =goal> step 11)
  (p exec1 =goal> step 11 ?manual> state free ==> +manual> cmd execute =goal> step 12)
  (p exec2 =goal> step 12 ?manual> state free ==> +manual> cmd execute -goal>))
(set-hand-location-fct 'left '(3 4))
(start-hand-at-key 'right "k")
(start-hand-at-mouse)
