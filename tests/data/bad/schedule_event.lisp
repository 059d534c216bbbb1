(defun note (&rest xs) xs)
(define-model m
  (schedule-event 0 'nobody)
  (schedule-event -1 'note)
  (schedule-event 0 note)
  (schedule-event 0 "cmd" :priority 'high)
  (schedule-event 0 "cmd" :output 'loud :params 3)
  (schedule-event 0 "cmd" :colour 'red))
