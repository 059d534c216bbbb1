;; The inner-speech model that looks: a domain whose scene says :vision t runs this model (a
;; domain's own model extends it as (define-model NAME (:extends inner-speech-vision) ...)).
;;
;; It is the inner-speech model with one step more: asked where an object is, the robot
;; remembers (the inner-where fact the runtime writes) and looks at once — a visual-location
;; request for a feature of the object's kind, then attention on it. The robot's camera puts
;; what it sees into the visicon (runtime/vision_source.py), each feature with ON-SETTING t
;; when the thing stands on the scene's setting surface.
;; * Nothing seen (the location request or the attention shift fails): the fact decides, as
;;   in the model without vision.
;; * Seen where it is remembered: the fact decides, as in the model without vision (the
;;   retrieval buffer kept, not harvested, for the productions that read it next).
;; * Seen elsewhere: the robot says so aloud, the fact in the retrieval buffer is changed to
;;   what was seen (so that, cleared, it is a belief of its own in memory), and that belief is
;;   recalled to decide, so the robot acts on where it sees the thing.

(clear-all)
(define-model inner-speech-vision (:extends inner-speech)
  ;; the slots the robot's camera gives its features (runtime/vision_source.py)
  (chunk-type seen-thing on on-setting)

  (p recall-where
     =goal> isa task state ready step recall-where obj =o
   ==>
     +retrieval> isa inner-where obj =o
     +visual-location> kind =o
     =goal> state looking)

  ;; the location found for the object asked about, not one the module stuffed
  (p look-at-object
     =goal> isa task state looking obj =o
     =visual-location> kind =o
     ?visual> state free
   ==>
     +visual> cmd move-attention screen-pos =visual-location
     =goal> state seeing)

  (p object-not-in-view
     =goal> isa task state looking
     ?visual-location> buffer failure
   ==>
     =goal> state where)

  (p object-not-attended
     =goal> isa task state seeing
     ?visual> state error
   ==>
     =goal> state where)

  (p seen-on-setting-as-remembered
     =goal> isa task state seeing
     =visual> on-setting t
     =retrieval> isa inner-where on-setting t
   ==>
     =retrieval>
     =goal> state where)

  (p seen-elsewhere-as-remembered
     =goal> isa task state seeing
     =visual> on-setting nil
     =retrieval> isa inner-where on-setting nil
   ==>
     =retrieval>
     =goal> state where)

  (p seen-not-remembered
     =goal> isa task state seeing
     =visual>
     ?retrieval> buffer failure
   ==>
     =goal> state where)

  (p seen-moved-off-setting
     =goal> isa task state seeing otext =t
     =visual> on-setting nil on =place
     =retrieval> isa inner-where on-setting t
     ?vocal> state free
   ==>
     !bind! =turn (concatenate 'string "The " =t " is not where I left it")
     +vocal> cmd speak string =turn
     =retrieval> on-setting nil place =place
     =goal> state echo-wait step seen-off-setting)

  (p seen-moved-on-setting
     =goal> isa task state seeing otext =t
     =visual> on-setting t on =place
     =retrieval> isa inner-where on-setting nil
     ?vocal> state free
   ==>
     !bind! =turn (concatenate 'string "The " =t " is not where I left it")
     +vocal> cmd speak string =turn
     =retrieval> on-setting t place =place
     =goal> state echo-wait step seen-on-setting)

  (p recall-seen-off-setting
     =goal> isa task state ready step seen-off-setting obj =o
   ==>
     +retrieval> isa inner-where obj =o on-setting nil
     =goal> state where)

  (p recall-seen-on-setting
     =goal> isa task state ready step seen-on-setting obj =o
   ==>
     +retrieval> isa inner-where obj =o on-setting t
     =goal> state where))

(tag inner-speech
  look-at-object object-not-in-view object-not-attended seen-on-setting-as-remembered
  seen-elsewhere-as-remembered seen-not-remembered seen-moved-off-setting seen-moved-on-setting
  recall-seen-off-setting recall-seen-on-setting)

(tag conflict seen-moved-off-setting seen-moved-on-setting)

(tag decision recall-seen-off-setting recall-seen-on-setting)
