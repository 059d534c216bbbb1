;; A location merged into memory and attended again: three words shown in turn at one place, so
;; each new location equals the one before and merges with it when harvested; attending the
;; merged chunk finds the new word's feature as ACT-R's merged chunk extensions make it (no
;; random draw), and the seeded retrievals after it keep Lisp's noise.
(clear-all)
(defvar *window* (open-exp-window "Words" :visible nil :x 0 :y 0 :width 200 :height 200))
(defun show (word) (clear-exp-window) (add-text-to-exp-window *window* word :x 50 :y 50))
(show "dog")
(define-model vis-merge
  (sgp :esc t :ans 0.3 :rt -5 :lf 0.2 :seed (3 0) :trace-detail high)
  (install-device *window*)
  (schedule-event 1 'show :params '("cat"))
  (schedule-event 2 'show :params '("pig"))
  (chunk-type word name meaning)
  (chunk-type task state)
  (add-dm (attend isa chunk) (read isa chunk) (recall isa chunk)
          (w1 isa word name "dog" meaning "bark") (w2 isa word name "cat" meaning "mew")
          (w3 isa word name "pig" meaning "oink") (g isa task state attend))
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
     +retrieval> isa word name =w
     =goal> state recall)
  (p recall
     =goal> isa task state recall
     =retrieval> meaning =m
   ==>
     !output! (=m)
     =goal> state attend))
