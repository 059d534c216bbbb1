;; partial_negated with a maximum similarity and difference of their own (:ms 0.3, :md -2).
;; Partial matching (:mp) with a negated slot test, with activation noise: the request
;; `kind =k - size =s` scores every chunk, the chunk holding the negated value penalised.
(clear-all)
(define-model partial-similarity
  (sgp :seed (9 0) :esc t :mp 1.5 :ms 0.3 :md -2 :ans 0.2 :rt -4 :v t)
  (chunk-type item kind size)
  (chunk-type probe kind size state)
  (define-chunks (animal) (plant) (small) (big) (first) (second) (third) (fourth) (done))
  (add-dm
   (mouse isa item kind animal size small)
   (whale isa item kind animal size big)
   (moss isa item kind plant size small)
   (tree isa item kind plant size big)
   (g isa probe kind animal size small state first))
  (set-similarities (animal plant -0.4) (small big -0.6))
  (goal-focus g)

  (p ask
     =goal> isa probe kind =k size =s state first
     ==>
     +retrieval> isa item kind =k - size =s
     =goal> state second)

  (p got
     =goal> isa probe state second
     =retrieval> isa item kind =k size =z
     ==>
     !output! (got =k =z)
     +retrieval> isa item kind plant - size big
     =goal> state third)

  (p missed
     =goal> isa probe state second
     ?retrieval> buffer failure
     ==>
     !output! (nothing)
     =goal> state done)

  (p noisy
     =goal> isa probe state third
     =retrieval> isa item kind =k size =z
     ==>
     !output! (then =k =z)
     +retrieval> isa item kind animal - size small
     =goal> state fourth)

  (p last
     =goal> isa probe state fourth
     =retrieval> isa item kind =k size =z
     ==>
     !output! (last =k =z)
     =goal> state done))
