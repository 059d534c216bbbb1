;; The keypad: start-hand-at-keypad at the file's top level, keys of the keypad by press-key
;; (punch and peck-recoil from the keypad position), hand-to-home and hand-to-keypad again,
;; hand-to-keypad when the hand is there already.
(clear-all)
(define-model manual-keypad
  (sgp :v t :trace-detail high)
  (chunk-type task step)
  (add-dm (g isa task step 1))
  (goal-focus g)
  (install-device '("motor" "keyboard"))
  (p five =goal> step 1 ?manual> state free ==> +manual> cmd press-key key "keypad-5" =goal> step 2)
  (p enter =goal> step 2 ?manual> state free ==> +manual> cmd press-key key "enter" =goal> step 3)
  (p seven =goal> step 3 ?manual> state free ==> +manual> cmd press-key key "keypad-7" =goal> step 4)
  (p zero =goal> step 4 ?manual> state free ==> +manual> cmd press-key key "keypad-0" =goal> step 5)
  (p home =goal> step 5 ?manual> state free ==> +manual> cmd hand-to-home =goal> step 6)
  (p j =goal> step 6 ?manual> state free ==> +manual> cmd press-key key "j" =goal> step 7)
  (p back =goal> step 7 ?manual> state free ==> +manual> cmd hand-to-keypad =goal> step 8)
  (p again =goal> step 8 ?manual> state free ==> +manual> cmd hand-to-keypad =goal> step 9)
  (p plus =goal> step 9 ?manual> state free ==> +manual> cmd press-key key "keypad-+" -goal>))
(start-hand-at-keypad)
