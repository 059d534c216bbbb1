(define-model m
  (chunk-type t1 s1)
  (define-chunks (a))
  (add-dm (g isa t1 s1 a))
  (p p1
     =goal> isa t1 s1 a
     ?retrieval> state free
     ?retrieval> buffer empty
     ==>
     *retrieval> s1 a
     *vocal> s1 a
     @goal> nowhere
     +retrieval> missing))
