;; Slot names given by variables (ACT-R 7.27's dynamic pattern matching): a slot name bound
;; as a value in one buffer names the slot tested in another, in the same buffer, in a
;; modification and in a retrieval request.
(clear-all)
(define-model var-slots
  (sgp :v t :trace-detail high)
  (chunk-type task which colour next state)
  (chunk-type entry colour size)
  (chunk-type note colour size mark)
  (define-chunks (colour) (size) (big) (small) (looked))
  (add-dm (g isa task which colour colour red next size)
          (e1 isa entry colour red size big)
          (e2 isa entry colour blue size small))
  (goal-focus g)

  (p ask
     =goal> isa task which =slot =slot =value
     ?retrieval> state free buffer empty
     ?imaginal> state free buffer empty
     ==>
     +retrieval> isa entry =slot =value
     +imaginal> isa note =slot =value)

  (p found
     =goal> isa task which =slot next =other
     =retrieval> =slot =v =other =w
     =imaginal> =slot =v
     ==>
     !output! (=slot =v =other =w)
     =imaginal> =other =w mark =w
     =goal> which =other state looked)

  (p wrong
     =goal> isa task which =slot
     =retrieval> - =slot red
     ==>
     !output! (wrong =slot))

  (p done
     =goal> isa task which size state looked
     =imaginal> mark =s
     ==>
     !output! (done =s)
     -goal>))
