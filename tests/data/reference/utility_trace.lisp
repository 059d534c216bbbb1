;; :ult, the utility-learning trace: rewards from productions and from !eval! trigger-reward,
;; a production with a fixed utility skipped, a non-numeric reward clearing the history.
(clear-all)
(define-model utility-trace
  (sgp :esc t :ul t :ult t :iu 2 :alpha 0.3 :v t)
  (chunk-type count n)
  (add-dm (g isa count n 6))
  (goal-focus g)
  (p step
     =goal> isa count n =n
     > n 2
     ==>
     !bind! =m (- =n 1)
     =goal> n =m)
  (p steady
     =goal> isa count n 2
     ==>
     =goal> n 1)
  (p odd
     =goal> isa count n 1
     ==>
     !eval! (trigger-reward 'nothing)
     =goal> n 0)
  (p last
     =goal> isa count n 0
     ==>
     !eval! (trigger-reward 7.5)
     -goal>)
  (spp step :reward 3)
  (spp steady :fixed-utility t :u 1))
