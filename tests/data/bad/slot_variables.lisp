(define-model m
 (chunk-type a b c)
 (p* unbound =goal> isa a =s 1 ==> -goal>)
 (p tested-only =goal> isa a - b =t =t 2 ==> -goal>)
 (p rhs-unbound =goal> isa a b =v ==> =goal> =w =v)
 (p query =goal> isa a b =s ?goal> =s free ==> =goal> c =s)
 (add-dm (x isa a =b 1)))
