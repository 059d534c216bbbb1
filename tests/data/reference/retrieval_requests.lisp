;; Request parameters (:recently-retrieved nil/t/reset, :rt-value, :mp-value), declarative
;; finsts (:declarative-num-finsts, :declarative-finst-span) and the retrieval buffer's queries.
(clear-all)
(define-model retrieval-requests
  (sgp :esc t :v t :declarative-num-finsts 2 :declarative-finst-span 0.6 :rt -1 :lf 0.1)
  (chunk-type item kind rank)
  (chunk-type task step)
  (define-chunks (tool) (s1) (s2) (s3) (s4) (s5) (s6) (s7) (s8))
  (add-dm
   (hammer isa item kind tool rank 1)
   (saw isa item kind tool rank 2)
   (drill isa item kind tool rank 3)
   (g isa task step s1))
  (goal-focus g)

  (p first
     =goal> isa task step s1
     ?retrieval> state free buffer empty
     ==>
     +retrieval> isa item kind tool :recently-retrieved nil
     =goal> step s2)

  (p second
     =goal> isa task step s2
     =retrieval> isa item rank =r
     ?retrieval> buffer requested
     ==>
     !output! (first =r)
     +retrieval> isa item kind tool :recently-retrieved nil
     =goal> step s3)

  (p third
     =goal> isa task step s3
     =retrieval> isa item rank =r
     ?retrieval> recently-retrieved t
     ==>
     !output! (second =r)
     +retrieval> isa item kind tool :recently-retrieved nil
     =goal> step s4)

  (p fourth
     =goal> isa task step s4
     =retrieval> isa item rank =r
     ==>
     !output! (third =r)
     +retrieval> isa item kind tool :recently-retrieved t
     =goal> step s5)

  (p fifth
     =goal> isa task step s5
     =retrieval> isa item rank =r
     ==>
     !output! (recent =r)
     +retrieval> isa item kind tool :rt-value 2
     =goal> step s6)

  (p sixth
     =goal> isa task step s6
     ?retrieval> buffer failure state error error t
     ==>
     !output! (above threshold 2 nothing)
     +retrieval> isa item kind tool rank 5 :mp-value 1 :recently-retrieved reset
     =goal> step s7)

  (p seventh
     =goal> isa task step s7
     =retrieval> isa item rank =r
     ==>
     !output! (nearest to 5 is =r)
     =goal> step s8))
