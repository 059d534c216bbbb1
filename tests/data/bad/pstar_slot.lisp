(define-model m
 (chunk-type a b)
 (p* x =goal> isa a b =s =s 1 ==> -goal>))
