;; initial_utility without utility learning: spp :reward is refused with ACT-R's warning.
;; :iu, the utility a production starts with unless spp gives it one, here above RIGHT's; then
;; rewards (utility learning, :reward on a production) bring RIGHT ahead.
(clear-all)
(define-model reward-without-ul
  (sgp :esc t :iu 5 :alpha 0.5 :v t)
  (chunk-type count n)
  (add-dm (g isa count n 8))
  (goal-focus g)

  (p left
     =goal> isa count n =n
     > n 0
     ==>
     !bind! =m (- =n 1)
     !output! (left =n)
     =goal> n =m)

  (p right
     =goal> isa count n =n
     > n 0
     ==>
     !bind! =m (- =n 1)
     !output! (right =n)
     =goal> n =m)

  (p done
     =goal> isa count n 0
     ==>
     -goal>)

  (spp right :u 4 :reward 12)
  (spp left :reward 0))
