;; Utility noise (:egs) with a fixed seed: three productions compete for the same goal on every
;; cycle, one of them below the utility threshold most of the time.
(clear-all)
(define-model noise-utility
  (sgp :seed (123 0) :esc t :egs 0.6 :ut -0.5 :v t)
  (chunk-type count n)
  (add-dm (g isa count n 15))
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

  (p rarely
     =goal> isa count n =n
     > n 0
     ==>
     !bind! =m (- =n 1)
     !output! (rarely =n)
     =goal> n =m)

  (p done
     =goal> isa count n 0
     ==>
     -goal>)

  (spp left :u 0.2)
  (spp rarely :u -1))
