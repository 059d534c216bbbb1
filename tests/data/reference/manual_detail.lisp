;; The manual module at :trace-detail medium, with no device installed: which of its events
;; show (the requests, clear, execute, a stroke on no device) and which only at high
;; (preparation, initiation, finishing).
(clear-all)
(define-model manual-detail
  (sgp :v t :trace-detail medium)
  (chunk-type task step)
  (add-dm (g isa task step 1))
  (goal-focus g)
  (p punch =goal> step 1 ?manual> state free ==> +manual> cmd punch hand left finger index =goal> step 2)
  (p key =goal> step 2 ?manual> state free ==> +manual> cmd press-key key "a" =goal> step 3)
  (p prepare =goal> step 3 ?manual> state free ==> +manual> cmd prepare style peck-recoil hand right finger index r 1 theta 0 =goal> step 4)
  (p execute =goal> step 4 ?manual> state free ==> +manual> cmd execute =goal> step 5)
  (p clear =goal> step 5 ?manual> state free ==> +manual> cmd clear -goal>))
