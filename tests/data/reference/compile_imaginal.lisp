;; Production compilation of the imaginal style, in the spirit of the tutorial's paired
;; associates: a probe word held in the imaginal buffer, its number retrieved and written
;; into it (*imaginal>), the buffer cleared for the next probe; rewards at the end of each.
(clear-all)
(define-model compile-imaginal
  (sgp :esc t :ul t :epl t :pct t :lf 0.1 :alpha 0.4 :nu 4 :v t)
  (chunk-type trial state turn)
  (chunk-type probe item answer)
  (chunk-type pair word number)
  (add-dm (start isa chunk) (retrieving isa chunk) (answering isa chunk) (done isa chunk)
          (dog isa chunk) (cat isa chunk)
          (p1 isa pair word dog number 1) (p2 isa pair word cat number 2)
          (g isa trial state start turn 1))
  (goal-focus g)

  (p read-dog
     =goal> isa trial state start turn 1
     ?imaginal> state free
     ==>
     +imaginal> isa probe item dog
     =goal> state retrieving turn 2)

  (p read-cat
     =goal> isa trial state start turn 2
     ?imaginal> state free
     ==>
     +imaginal> isa probe item cat
     =goal> state retrieving turn 1)

  (p retrieve
     =goal> isa trial state retrieving
     =imaginal> isa probe item =w
     ==>
     +retrieval> isa pair word =w
     =imaginal>
     =goal> state answering)

  (p answer
     =goal> isa trial state answering
     =imaginal> isa probe item =w
     =retrieval> isa pair word =w number =n
     ==>
     *imaginal> answer =n
     =goal> state done)

  (p next
     =goal> isa trial state done
     =imaginal> isa probe answer =n
     ?imaginal> state free
     ==>
     !output! (answer =n)
     -imaginal>
     =goal> state start)

  (spp next :reward 5))
