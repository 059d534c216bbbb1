;; Modification requests (*goal>, *imaginal>) and overwriting a buffer with a named chunk
;; (@goal> chunk) or with a chunk made from a spec (@imaginal> slots).
(clear-all)
(define-model goal-requests
  (sgp :v t :trace-detail high)
  (chunk-type step name next)
  (chunk-type note text)
  (define-chunks (one) (two) (three) (first) (second))
  (add-dm (start isa step name one next two)
          (other isa step name three next two))
  (goal-focus start)

  (p first
     =goal> isa step name one next =n
     ==>
     *goal> name =n
     +imaginal> isa note text first)

  (p second
     =goal> isa step name two
     =imaginal> isa note text first
     ==>
     *imaginal> text second
     @goal> other)

  (p third
     =goal> isa step name three
     =imaginal> isa note text second
     ==>
     !output! (done =goal =imaginal)
     @imaginal> isa note text =goal
     -goal>))
