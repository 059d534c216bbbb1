;; The manual module's states: a request while features are being prepared jams (Lisp's
;; warning), prepare then execute, execute with nothing prepared, clear, and the
;; processor / execution / last-command queries, with :motor-feature-prep-time,
;; :motor-initiation-time, :motor-burst-time and :key-closure-time changed.
(clear-all)
(define-model manual-states
  (sgp :v t :trace-detail high :motor-feature-prep-time 0.04 :motor-initiation-time 0.06
       :motor-burst-time 0.03 :key-closure-time 0.02)
  (chunk-type task step)
  (define-chunks (none isa chunk))
  (add-dm (g isa task step 1))
  (goal-focus g)
  (p first =goal> step 1 ?manual> state free ==> +manual> cmd press-key key "d" =goal> step 2)
  (p jam =goal> step 2 ?manual> preparation busy ==> +manual> cmd press-key key "k" =goal> step 3)
  (p prepare =goal> step 3 ?manual> state free ==> +manual> cmd prepare style punch hand right finger ring =goal> step 4)
  (p prepared =goal> step 4 ?manual> state free last-command prepare ==> +manual> cmd execute =goal> step 5)
  (p executing =goal> step 5 ?manual> processor busy ==> !output! (processor busy) =goal> step 6)
  (p free-proc =goal> step 6 ?manual> processor free execution busy ==> !output! (execution busy) =goal> step 7)
  (p again =goal> step 7 ?manual> state free ==> +manual> cmd execute =goal> step 8)
  (p clear =goal> step 8 ?manual> state free ==> +manual> cmd clear =goal> step 9)
  (p cleared =goal> step 9 ?manual> state free last-command none ==> +manual> cmd execute =goal> step 10)
  (p after =goal> step 10 ?manual> state free ==> +manual> cmd press-key key "l" =goal> step 11)
  (p bad =goal> step 11 ?manual> state free ==> +manual> cmd press-key key "no-such-key" =goal> step 12)
  (p wrong =goal> step 12 ?manual> state free ==> +manual> cmd wave hand left -goal>))
(install-device '("motor" "keyboard"))
