;; Slots a variable names that no chunk has yet: a modification, a modification request and an
;; overwrite extend the buffer's chunk (ACT-R's EXTEND-BUFFER-CHUNK, once per new slot), a
;; request extends the slots unseen; the conflict-set trace shows the slot names instantiated.
(clear-all)
(define-model var-slots-extend
  (sgp :v t :trace-detail high :cst t)
  (chunk-type names first second third fourth)
  (chunk-type holder state)
  (define-chunks (alpha) (beta) (gamma) (delta) (one) (done))
  (add-dm (n isa names first alpha second beta third gamma fourth delta))
  (goal-focus n)

  (p start
     =goal> isa names first =a second =b third =c
     ?imaginal> state free buffer empty
     ==>
     =goal> =a 1
     *goal> =b 2
     +imaginal> isa holder =c 3)

  (p again
     =goal> isa names first =a second =b third =c fourth =d =a 1 =b 2
     =imaginal> =c 3
     ?imaginal> state free
     ==>
     =goal> =a one
     =imaginal> =c 4
     @retrieval> isa holder =d 5 state done)

  (p last
     =goal> first =a third =c fourth =d =a one
     =imaginal> =c 4
     =retrieval> =d =x
     ==>
     !output! (=d =x)
     =imaginal> =d =x
     -goal>))
