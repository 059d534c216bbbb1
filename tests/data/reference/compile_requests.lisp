;; Production compilation of goal requests (+goal>) and modification requests (*goal>), a
;; retrieval harvested and requested again in one production, a retrieval buffer left
;; unharvested (:do-not-harvest), and the goal's buffer variable in a second production.
(clear-all)
(define-model compile-requests
  (sgp :esc t :ul t :epl t :pct t :lf 0.02 :do-not-harvest retrieval :v t)
  (chunk-type step state item owner)
  (chunk-type pair key value)
  (add-dm (one isa chunk) (two isa chunk) (three isa chunk) (four isa chunk) (five isa chunk)
          (six isa chunk) (seven isa chunk) (k1 isa chunk) (k2 isa chunk) (v1 isa chunk) (v2 isa chunk)
          (p1 isa pair key k1 value k2) (p2 isa pair key k2 value v2)
          (g isa step state one item k1))
  (goal-focus g)

  (p begin
     =goal> isa step state one item =k
     ==>
     *goal> state two
     +retrieval> isa pair key =k)

  (p follow
     =goal> isa step state two
     =retrieval> isa pair key =k value =v
     ==>
     +retrieval> isa pair key =v
     =goal> state three item =v)

  (p arrive
     =goal> isa step state three item =k
     =retrieval> isa pair key =k value =v
     ==>
     =goal> state four item =v)

  (p peek
     =goal> isa step state four
     =retrieval> isa pair value =v
     ==>
     =goal> state five)

  (p new-goal
     =goal> isa step state five
     ==>
     +goal> isa step state six owner =goal)

  (p own
     =goal> isa step state six owner =o
     ==>
     =goal> state seven owner =goal))
