;; compile_count with :ult t: the utility trace of a production compilation makes again, pulled
;; towards its first parent's utility (counting by retrievals and goal modifications, composed
;; into productions that count without retrieving; a restart with its reward).
(clear-all)
(define-model compile-count
  (sgp :esc t :ul t :epl t :pct t :v t :ult t)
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
