;; A goal changed by a client's mod-focus: the change is an event, so it waits for the next run
;; and wakes conflict resolution there (a task that sets the goal's state between runs).
(clear-all)
(define-model mod-focus
  (sgp :v t)
  (chunk-type listen state)
  (define-chunks (g isa listen state waiting) (waiting) (hearing) (done))
  (p heard
     =goal>
       state hearing
   ==>
     =goal>
       state done)
  (goal-focus g))
