;; An experiment window from a model file: text and a button, installed for the model; the model
;; reads the text, moves the mouse to the button and clicks it, and the button's action (a
;; function of the file) clears the window.
(clear-all)
(defvar *clicked* nil)
(defun clicked () (setq *clicked* t) (clear-exp-window))
(defvar *window* (open-exp-window "Choice" :visible nil :width 300 :height 200 :x 0 :y 0))
(add-text-to-exp-window *window* "press" :x 20 :y 20)
(add-button-to-exp-window *window* :text "go" :x 100 :y 100 :action 'clicked)
(define-model agi-button
  (sgp :needs-mouse t :trace-detail high)
  (install-device *window*)
  (start-hand-at-mouse)
  (chunk-type task state)
  (add-dm (find isa chunk) (read isa chunk) (move isa chunk) (click isa chunk) (done isa chunk)
          (g isa task state find))
  (goal-focus g)
  (p find-text
     =goal> isa task state find
     =visual-location> kind text
     ?visual> state free
   ==>
     +visual> cmd move-attention screen-pos =visual-location
     =goal> state read)
  (p find-button
     =goal> isa task state read
     =visual> value "press"
   ==>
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
     =goal> state done)
  (p done
     =goal> isa task state done
     ?manual> state free
   ==>
     -goal>))
