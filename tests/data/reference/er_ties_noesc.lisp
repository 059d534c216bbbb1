;; er_ties without :esc: the tied chunks picked among as memory lists them.
;; :er t: equal activations and equal utilities are broken at random from the seeded stream
;; (random-item among the tied chunks, permute-list among the tied productions).
(clear-all)
(define-model er-ties-noesc
  (sgp :seed (31 0) :er t :v t)
  (chunk-type item kind name)
  (chunk-type count n)
  (define-chunks (fruit))
  (add-dm
   (apple isa item kind fruit name apple)
   (pear isa item kind fruit name pear)
   (plum isa item kind fruit name plum)
   (fig isa item kind fruit name fig)
   (g isa count n 10))
  (goal-focus g)

  (p ask-a
     =goal> isa count n =n
     > n 0
     ?retrieval> state free
     ==>
     !bind! =m (- =n 1)
     +retrieval> isa item kind fruit
     =goal> n =m)

  (p ask-b
     =goal> isa count n =n
     > n 0
     ?retrieval> state free
     ==>
     !bind! =m (- =n 1)
     !output! (b =n)
     +retrieval> isa item kind fruit
     =goal> n =m)

  (p got
     ?goal> buffer full
     =retrieval> isa item name =x
     ==>
     !output! (got =x))

  (p done
     =goal> isa count n 0
     ?retrieval> state free
     ==>
     -goal>))
