;; The vocal module's clear: during a preparation (no jam: the preparation completes, but the
;; movement is forgotten) and when free, then the same text again (all its features anew).
(clear-all)
(define-model speech-clear
  (sgp :v t :trace-detail high)
  (chunk-type task step)
  (add-dm (g isa task step 1))
  (goal-focus g)
  (p one =goal> step 1 ?vocal> state free ==> +vocal> cmd speak string "hello" =goal> step 2)
  (p jam =goal> step 2 ?vocal> preparation busy ==> +vocal> cmd clear =goal> step 3)
  (p two =goal> step 3 ?vocal> state free ==> +vocal> cmd clear =goal> step 4)
  (p three =goal> step 4 ?vocal> state free ==> +vocal> cmd speak string "hello" -goal>))
