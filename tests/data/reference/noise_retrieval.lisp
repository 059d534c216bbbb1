;; Transient (:ans) and permanent (:pas) activation noise with a fixed seed: twelve retrievals
;; of an animal among chunks of two slot signatures, some below the threshold.
(clear-all)
(define-model noise-retrieval
  (sgp :seed (42 0) :esc t :ans 0.4 :pas 0.2 :rt 0.5 :v t)
  (chunk-type item kind size name)
  (chunk-type count n)
  (define-chunks (animal) (mineral) (small) (medium) (large))
  (add-dm
   (cat isa item kind animal size small name cat)
   (dog isa item kind animal size medium name dog)
   (horse isa item kind animal size large name horse)
   (ant isa item kind animal name ant)
   (bee isa item kind animal name bee)
   (rock isa item kind mineral size small name rock)
   (g isa count n 12))
  (goal-focus g)

  (p ask
     =goal> isa count n =n
     > n 0
     ?retrieval> state free
     ==>
     !bind! =m (- =n 1)
     +retrieval> isa item kind animal
     =goal> n =m)

  (p got
     ?goal> buffer full
     =retrieval> isa item name =x
     ==>
     !output! (got =x))

  (p missed
     ?goal> buffer full
     ?retrieval> buffer failure
     ==>
     !output! (nothing)
     -retrieval>)

  (p done
     =goal> isa count n 0
     ?retrieval> state free
     ==>
     -goal>))
