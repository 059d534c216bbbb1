(define-model m
  (chunk-type t1 s1)
  (add-dm a (e isa t1))
  (add-dm ("a" isa t1))
  (add-dm (b isa t1 s1))
  (add-dm (c isa t1 < s1 1))
  (define-chunks (d isa)))
