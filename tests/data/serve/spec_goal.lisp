;; A goal a client sets from a (slot value ...) spec by schedule-set-buffer-chunk, as the
;; tutorial's categorize task presents each attribute.
(clear-all)
(define-model spec-goal
  (sgp :v t)
  (chunk-type task state)
  (define-chunks (go) (done))
  (p start =goal> state go ==> =goal> state done))
