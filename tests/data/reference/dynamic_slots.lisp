;; Dynamic slots: a modification adds a slot no chunk-type declares (ACT-R warns as it
;; defines the production), which later productions test.
(clear-all)
(define-model dynamic-slots
  (sgp :v t :trace-detail high)
  (chunk-type pair low high)
  (chunk-type job state)
  (define-chunks (start) (compared) (extended) (finished))
  (add-dm (g isa pair low 3 high 7) (j isa job state start))
  (goal-focus g)

  (p compare
     =goal> isa pair low =l high =h
     < low 5
     > high 5
     <= low =h
     >= high =l
     - low =h
     ?goal> buffer full buffer unrequested state free
     ?imaginal> buffer empty state free
     ==>
     !output! (low =l high =h)
     +imaginal> isa job state compared)

  (p seen
     =goal> isa pair low =l
     - high nil
     =imaginal> isa job state compared
     ?imaginal> buffer requested
     ==>
     =goal> extra =l
     =imaginal> state extended)

  (p extended
     =goal> isa pair extra =x
     =imaginal> isa job state extended
     ?imaginal> state free
     ==>
     !output! (extra slot holds =x)
     +goal> isa job state finished)

  (p done
     =goal> isa job state finished
     ?goal> buffer requested
     ==>
     !output! (done)
     -goal>))
