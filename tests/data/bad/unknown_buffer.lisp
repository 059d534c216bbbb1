(define-model m
  (p p1
     =goal> isa chunk
     =temporal> isa chunk
     ?manuel> state free
     ==>
     +imagined> isa chunk
     =goal>))
