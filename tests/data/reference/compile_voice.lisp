;; Production compilation of the perceptual (aural, aural-location) and motor (vocal) styles:
;; a model that says numbers aloud and listens to its own voice, its speaking and attending
;; composed with the goal's steps.
(clear-all)
(define-model compile-voice
  (sgp :esc t :ul t :epl t :pct t :v t)
  (chunk-type say word next state)
  (add-dm (two isa chunk) (three isa chunk) (four isa chunk) (listen isa chunk) (hear isa chunk)
          (g isa say word "one" next two state speak))
  (goal-focus g)

  (p speak
     =goal> isa say word =w state speak
     ?vocal> state free
     ==>
     +vocal> cmd speak string =w
     =goal> state listen)

  (p attend
     =goal> isa say state listen
     =aural-location> isa audio-event location self
     ?aural> state free
     ==>
     +aural> event =aural-location
     =goal> state hear)

  (p heard-two
     =goal> isa say state hear next two
     =aural> isa sound content =c
     ==>
     !output! (heard =c)
     =goal> word "two" next three state speak)

  (p heard-three
     =goal> isa say state hear next three
     =aural> isa sound content =c
     ==>
     !output! (heard =c)
     =goal> word "three" next four state speak)

  (p heard-four
     =goal> isa say state hear next four
     =aural> isa sound content =c
     ?vocal> state free
     ==>
     !output! (heard =c)
     +vocal> cmd speak string "done"
     -goal>))
