;; :randomize-time with the vocal and aural modules: feature preparation (vocal), the delay
;; before a sound is detected and the time to encode it (aural), with production times varied
;; too (:vpft): every draw from the one seeded stream, in the order ACT-R takes them.
(clear-all)
(define-model randomize-voice
  (sgp :seed (31 5) :randomize-time t :vpft t :esc t :v t :trace-detail high)
  (chunk-type say word next state)
  (add-dm (two isa chunk) (three isa chunk) (four isa chunk)
          (listen isa chunk) (whisper isa chunk) (hear isa chunk)
          (g isa say word "one" next two state speak))
  (goal-focus g)

  (p speak
     =goal> isa say word =w state speak
     ?vocal> state free
     ==>
     +vocal> cmd speak string =w
     =goal> state listen)

  (p whisper
     =goal> isa say word =w state whisper
     ?vocal> state free
     ==>
     +vocal> cmd subvocalize string =w
     =goal> state listen)

  (p attend
     =goal> isa say state listen
     =aural-location> isa audio-event - location nil
     ?aural> state free
     ==>
     +aural> event =aural-location
     =goal> state hear)

  (p heard-two
     =goal> isa say state hear next two
     =aural> isa sound content =c
     ==>
     !output! (heard =c)
     =goal> word "two" next three state whisper)

  (p heard-three
     =goal> isa say state hear next three
     =aural> isa sound content =c
     ==>
     !output! (heard =c)
     =goal> word "three" next four state speak)

  (p heard-four
     =goal> isa say state hear next four
     =aural> isa sound content =c
     ==>
     !output! (heard =c)
     -goal>))
