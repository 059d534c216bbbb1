(define-model m
  (p p1
     =goal> isa chunk
     =temporal> isa chunk
     ?manuel> state free
     ==>
     +visual-locaton> isa chunk
     =goal>))
