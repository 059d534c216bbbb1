;; Production compilation with the visual, visual-location and manual buffers (the perceptual and
;; motor styles): a word read from an experiment window, its key retrieved and pressed, the
;; window changed by scheduled events, compiled productions firing on the later words.
(clear-all)
(defvar *window* (open-exp-window "Pairs" :visible nil :x 0 :y 0 :width 300 :height 300))
(defun show (word) (clear-exp-window) (add-text-to-exp-window *window* word :x 100 :y 100))
(show "dog")
(define-model compile-vision
  (sgp :esc t :epl t :pct t :ul t :lf .5 :trace-detail high :v t)
  (install-device *window*)
  (schedule-event 3 'show :params '("cat"))
  (schedule-event 6 'show :params '("dog"))
  (schedule-event 9 'show :params '("cat"))
  (chunk-type pair word key)
  (chunk-type task state)
  (add-dm (p1 isa pair word "dog" key "d") (p2 isa pair word "cat" key "c")
          (attend isa chunk) (read isa chunk) (recall isa chunk) (g isa task state attend))
  (goal-focus g)
  (p attend
     =goal> isa task state attend
     =visual-location>
     ?visual> state free
   ==>
     +visual> cmd move-attention screen-pos =visual-location
     =goal> state read)
  (p read
     =goal> isa task state read
     =visual> value =w
   ==>
     +retrieval> isa pair word =w
     =goal> state recall)
  (p recall
     =goal> isa task state recall
     =retrieval> key =k
     ?manual> state free
   ==>
     +manual> cmd press-key key =k
     =goal> state attend))
