(clear-all)
(define-model m
  (chunk-type add arg1 sum)
  (add-dm (g isa add arg1 one) (one isa chunk))
  (p start
     =goal> isa add arg1 =a sum nil
   ==>
     =goal
       sum =a)
  (p start
     =goal> isa add sum =s
   ==>
     -goal>)
