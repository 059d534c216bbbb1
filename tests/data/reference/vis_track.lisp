;; Vision: start-tracking — both buffers filled with the tracked feature's chunks, a move of the
;; feature (modify-visicon-features) followed by the visual-location and visual chunks, the
;; module busy while tracking, and the tracked feature deleted (tracking fails: the visual
;; buffer cleared, ?visual> state error).
(clear-all)
(defvar *feats* nil)
(define-model vis-track
  (sgp :v t :trace-detail high)
  (chunk-type goal state)
  (define-chunks (find) (attend) (track) (moving) (moved) (gone) (stop))
  (add-dm (g isa goal state find))
  (goal-focus g)
  (p find
     =goal> state find
     ==>
     +visual-location> kind oval
     =goal> state attend)
  (p attend
     =goal> state attend
     =visual-location>
     ?visual> state free
     ==>
     +visual> cmd move-attention screen-pos =visual-location
     =goal> state track)
  (p track
     =goal> state track
     =visual> oval t
     ==>
     +visual> cmd start-tracking
     =goal> state moving)
  (p move
     =goal> state moving
     =visual-location> screen-x =x
     =visual> screen-pos =p
     ?visual> state busy
     ==>
     !output! (tracking =x =p)
     !eval! (modify-visicon-features (list (first *feats*) 'screen-x 80 'screen-y 90))
     =visual-location>
     =visual>
     =goal> state moved)
  (p moved
     =goal> state moved
     =visual-location> screen-x 80 screen-y =y
     =visual> screen-pos =p
     ==>
     !output! (followed =y =p)
     !eval! (delete-visicon-features (first *feats*))
     =visual-location>
     =visual>
     =goal> state gone)
  (p gone
     =goal> state gone
     ?visual> state error buffer empty
     ==>
     !output! (lost)
     +visual> cmd clear
     =goal> state stop))
(setf *feats* (add-visicon-features '(isa (visual-location oval) screen-x 50 screen-y 50 width 10 height 10)
                                    '(isa (visual-location text) screen-x 10 screen-y 10 value (text "x"))))
