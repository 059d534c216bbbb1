;; Base-level learning with the two most recent references kept (:ol 2):
;; rehearsals merge buffer copies back into memory, and retrieval times follow the decay.
(clear-all)
(define-model base-levels-ol2
  (sgp :esc t :bll 0.5 :ol 2 :blc 0.2 :lf 0.3 :le 0.8 :rt -3 :v t)
  (chunk-type fact word)
  (chunk-type count n)
  (define-chunks (tulip) (rose))
  (add-dm (f1 isa fact word tulip) (f2 isa fact word rose) (g isa count n 6))
  (set-base-levels (f1 3 -20) (f2 1 -2))
  (goal-focus g)

  (p rehearse
     =goal> isa count n =n
     > n 3
     ?retrieval> state free
     ==>
     !bind! =m (- =n 1)
     +retrieval> isa fact word rose
     =goal> n =m)

  (p recall
     =goal> isa count n =n
     <= n 3
     > n 0
     ?retrieval> state free
     ==>
     !bind! =m (- =n 1)
     +retrieval> isa fact word tulip
     =goal> n =m)

  (p got
     ?goal> buffer full
     =retrieval> isa fact word =w
     ==>
     !output! (got =w)
     -retrieval>)

  (p done
     =goal> isa count n 0
     ?retrieval> state free
     ==>
     -goal>))
