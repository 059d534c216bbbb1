;; The manual buffer's last command: an invalid command and a request missing a feature are
;; warned about (Lisp's warnings) and are still the last command.
(clear-all)
(define-model manual-last-command
  (sgp :v t :trace-detail high)
  (chunk-type task step)
  (define-chunks (wave isa chunk))
  (add-dm (g isa task step 1))
  (goal-focus g)
  (p wrong =goal> step 1 ?manual> state free ==> +manual> cmd wave hand left =goal> step 2)
  (p noticed =goal> step 2 ?manual> last-command wave ==> !output! (last wave) =goal> step 3)
  (p missing =goal> step 3 ?manual> state free ==> +manual> cmd punch hand left =goal> step 4)
  (p noticed2 =goal> step 4 ?manual> last-command punch ==> !output! (last punch) -goal>))
