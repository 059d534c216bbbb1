;; Vision: attention and finsts — :visual-num-finsts 2 running out (a feature attended again
;; once its finst is taken), re-encoding when the attended feature changes (modify-visicon-features
;; from !eval!) and when it goes away (?visual> state error), a scene change
;; (delete-all-visicon-features, ?visual> scene-change), +visual> clear and the state queries.
(clear-all)
(defvar *feats* nil)
(define-model vis-attend
  (sgp :v t :trace-detail high :visual-num-finsts 2 :seed (7 0))
  (chunk-type goal state n)
  (define-chunks (look) (see) (change) (changed) (remove) (removed) (scene) (cleared) (stop) (dot))
  (add-dm (g isa goal state look n 0))
  (goal-focus g)
  (p look
     =goal> state look
     ?visual> state free
     ==>
     +visual-location> :attended nil screen-x lowest
     =goal> state see)
  (p attend
     =goal> state see
     =visual-location>
     ?visual> state free
     ==>
     +visual> cmd move-attention screen-pos =visual-location)
  (p count
     =goal> state see n =n
     < n 4
     =visual> value =v
     ?visual> last-command move-attention
     ==>
     !bind! =m (+ =n 1)
     !output! (saw =v =m)
     =goal> state look n =m)
  (p change
     =goal> state see n 4
     =visual> value =v
     ==>
     !output! (changing =v)
     !eval! (modify-visicon-features (list (second *feats*) 'value "z"))
     =goal> state changed)
  (p changed
     =goal> state changed
     =visual> value "z"
     ?visual> state free
     ==>
     !output! (now z)
     !eval! (delete-visicon-features (second *feats*))
     =goal> state removed)
  (p removed
     =goal> state removed
     ?visual> state error
     ==>
     !output! (gone)
     !eval! (delete-all-visicon-features)
     !eval! (add-visicon-features '(screen-x 5 screen-y 5 kind dot))
     =goal> state scene)
  (p scene
     =goal> state scene
     ?visual> scene-change t
     ==>
     !output! (scene changed)
     +visual> cmd clear
     =goal> state cleared)
  (p cleared
     =goal> state cleared
     ?visual> state free preparation free
     ==>
     !output! (cleared)
     -goal>))
(setf *feats* (add-visicon-features '(isa (visual-location text) screen-x 10 screen-y 10 value (text "a"))
                                    '(isa (visual-location text) screen-x 20 screen-y 10 value (text "b"))
                                    '(isa (visual-location text) screen-x 30 screen-y 10 value (text "c"))))
