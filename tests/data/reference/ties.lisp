;; Without :er, equal utilities go to the production tested last (source order), with or
;; without :esc; spp :u decides otherwise.
(clear-all)
(define-model ties
  (sgp :v t)
  (chunk-type count n)
  (add-dm (g isa count n 3))
  (goal-focus g)

  (p first-written
     =goal> isa count n =n
     > n 0
     ==>
     !bind! =m (- =n 1)
     !output! (first =n)
     =goal> n =m)

  (p last-written
     =goal> isa count n =n
     > n 1
     ==>
     !bind! =m (- =n 1)
     !output! (last =n)
     =goal> n =m)

  (p done
     =goal> isa count n 0
     ==>
     -goal>))
