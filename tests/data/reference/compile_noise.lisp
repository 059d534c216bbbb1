;; Production compilation with utility and activation noise from a seeded stream: the
;; compiled productions draw their noise in conflict resolution after the model's own, in
;; the order ACT-R makes them; :nu and :alpha their own.
(clear-all)
(define-model compile-noise
  (sgp :seed (12 3) :esc t :ul t :epl t :egs 0.4 :ans 0.3 :rt -1 :nu 3 :alpha 0.3 :v t)
  (chunk-type count-order first second)
  (chunk-type count start state)
  (add-dm (start isa chunk) (counting isa chunk))
  (add-dm (a isa count-order first 1 second 2)
          (b isa count-order first 2 second 3)
          (c isa count-order first 3 second 4)
          (g isa count start 1 state start))
  (goal-focus g)

  (p start
     =goal> isa count start =n state start
     ==>
     +retrieval> isa count-order first =n
     =goal> state counting)

  (p increment
     =goal> isa count start =n state counting
     =retrieval> isa count-order first =n second =m
     ==>
     !output! (=m)
     =goal> start =m state start)

  (p restart
     =goal> isa count state counting
     ?retrieval> buffer failure
     ==>
     =goal> start 1 state start)
  (spp restart :reward 10))
