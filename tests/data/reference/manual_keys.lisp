;; The manual module on the virtual keyboard: press-key for keys of each hand and finger (punch
;; on the home row, peck-recoil elsewhere), features re-used between movements of one style, a
;; request made while the last movement executes (?manual> preparation free), explicit punch,
;; peck and peck-recoil requests, point-hand-at-key and hand-to-home.
(clear-all)
(define-model manual-keys
  (sgp :v t :trace-detail high)
  (chunk-type task step)
  (add-dm (g isa task step 1))
  (goal-focus g)
  (p a =goal> step 1 ?manual> state free ==> +manual> cmd press-key key "a" =goal> step 2)
  (p s =goal> step 2 ?manual> state free ==> +manual> cmd press-key key "s" =goal> step 3)
  (p j =goal> step 3 ?manual> preparation free ==> +manual> cmd press-key key "j" =goal> step 4)
  (p j-again =goal> step 4 ?manual> state free ==> +manual> cmd press-key key j =goal> step 5)
  (p g =goal> step 5 ?manual> state free ==> +manual> cmd press-key key "g" =goal> step 6)
  (p h =goal> step 6 ?manual> state free ==> +manual> cmd press-key key "h" =goal> step 7)
  (p one =goal> step 7 ?manual> state free ==> +manual> cmd press-key key 1 =goal> step 8)
  (p space =goal> step 8 ?manual> state free ==> +manual> cmd press-key key "space" =goal> step 9)
  (p return =goal> step 9 ?manual> state free ==> +manual> cmd press-key key "return" =goal> step 10)
  (p punch =goal> step 10 ?manual> state free ==> +manual> cmd punch hand left finger middle =goal> step 11)
  (p peck =goal> step 11 ?manual> state free ==> +manual> cmd peck hand right finger index r 1 theta 0 =goal> step 12)
  (p recoil =goal> step 12 ?manual> state free ==> +manual> cmd peck-recoil hand left finger ring r 1 theta 1.57 =goal> step 13)
  (p point =goal> step 13 ?manual> state free ==> +manual> cmd point-hand-at-key hand right to-key "b" =goal> step 14)
  (p at-b =goal> step 14 ?manual> state free ==> +manual> cmd press-key key "b" =goal> step 15)
  (p home =goal> step 15 ?manual> state free ==> +manual> cmd hand-to-home hand right =goal> step 16)
  (p done =goal> step 16 ?manual> state free ==> +manual> cmd press-key key "k" -goal>))
(install-device '("motor" "keyboard"))
