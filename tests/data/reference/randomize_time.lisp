;; :randomize-time with production firing times (:vpft) and imaginal delays (:vidt) varying,
;; interleaved with utility noise (:egs): the draws of all three come from the one stream.
(clear-all)
(define-model randomize-time
  (sgp :seed (2024 7) :randomize-time 4 :vpft t :vidt t :esc t :egs 0.3 :v t)
  (chunk-type count n)
  (chunk-type note k)
  (add-dm (g isa count n 8))
  (goal-focus g)

  (p imagine
     =goal> isa count n =n
     > n 0
     ?imaginal> state free
     ==>
     !bind! =m (- =n 1)
     +imaginal> isa note k =n
     =goal> n =m)

  (p look
     ?goal> buffer full
     =imaginal> isa note k =k
     ==>
     !output! (note =k)
     -imaginal>)

  (p glance
     ?goal> buffer full
     =imaginal> isa note k =k
     ==>
     !output! (glance =k)
     -imaginal>)

  (p done
     =goal> isa count n 0
     ?imaginal> state free
     ==>
     -goal>)

  (spp glance :u -0.2))
