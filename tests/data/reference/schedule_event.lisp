;; schedule-event in a model: a function of the model's called at set times, with params, a
;; module, priorities, :details, :output levels (nil: no line) and :time-in-ms.
(clear-all)
(defvar *seen* nil)
(defun note (&rest xs) (setq *seen* (cons xs *seen*)))
(define-model schedule-event
  (sgp :trace-detail high)
  (chunk-type step n)
  (add-dm (g isa step n 0))
  (goal-focus g)
  (schedule-event 0 'note :output 'medium)
  (schedule-event .5 'note :params '(3) :module 'foo :priority 5)
  (schedule-event .5 'note :params '(first) :priority :max)
  (schedule-event 700 'note :params '(bar "a string") :details "a detail" :output 'low :time-in-ms t)
  (schedule-event .8 'note :params '(quiet) :output nil)
  (schedule-event .9 'note :output 'high)
  (p count
     =goal> isa step n 0
   ==>
     =goal> n 1))
