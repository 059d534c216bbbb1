;; A model for a task its client builds: it finds the letter in the window, reads it and types
;; it, then puts its hand on the mouse, finds the window's button, moves the mouse to it and
;; clicks it.
(clear-all)
(define-model key-task
  (sgp :needs-mouse t :trace-detail low)
  (chunk-type task state)
  (add-dm (find isa chunk) (read isa chunk) (button isa chunk) (move isa chunk) (click isa chunk)
          (done isa chunk) (g isa task state find))
  (goal-focus g)
  (p find-letter
     =goal> isa task state find
     =visual-location> kind text
     ?visual> state free
   ==>
     +visual> cmd move-attention screen-pos =visual-location
     =goal> state read)
  (p type-letter
     =goal> isa task state read
     =visual> value =letter
     ?manual> state free
   ==>
     +manual> cmd press-key key =letter
     =goal> state button)
  (p find-button
     =goal> isa task state button
     ?manual> state free
   ==>
     +manual> cmd hand-to-mouse
     +visual-location> kind oval
     =goal> state move)
  (p move
     =goal> isa task state move
     =visual-location>
     ?manual> state free
   ==>
     +manual> cmd move-cursor loc =visual-location
     =goal> state click)
  (p click
     =goal> isa task state click
     ?manual> state free
   ==>
     +manual> cmd click-mouse
     =goal> state done))
