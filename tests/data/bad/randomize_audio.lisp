(define-model m
  (sgp :randomize-time t :vpft t)
  (p hear
     =aural-location> kind word
     ==>
     +aural> event =aural-location))
