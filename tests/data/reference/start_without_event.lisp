;; A goal put in its buffer by set-buffer-chunk, which schedules no event: the first conflict
;; resolution comes from the reset, at time 0, and the model starts.
(clear-all)
(define-model start-without-event
  (sgp :v t :trace-detail high)
  (chunk-type count-to n)
  (add-dm (task isa count-to n 1))
  (p step =goal> isa count-to n =n - n 3 ==> !bind! =next (+ =n 1) =goal> n =next)
  (p done =goal> isa count-to n 3 ==> -goal>)
  (set-buffer-chunk 'goal 'task))
