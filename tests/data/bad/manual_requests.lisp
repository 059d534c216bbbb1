(define-model m
  (sgp :v nil)
  (p p1
     =goal> isa chunk
     ?manual> preparation maybe last-command press-key
     ==>
     +manual> cmd press-key key "a" finger index)
  (p p2
     =goal> isa chunk
     ?manual> state free
     ==>
     +manual> isa punch hand left finger index speed 3)
  (p p3
     =goal> isa chunk
     ?manual> processor free
     ==>
     *manual> cmd press-key)
  (install-device '("motor")))
