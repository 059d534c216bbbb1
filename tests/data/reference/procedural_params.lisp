;; Procedural parameters: :dat, spp :at, :do-not-harvest, utility learning (:ul, :alpha) with
;; trigger-reward from !eval! and :reward, utility noise, chunk-type defaults and :include.
(clear-all)
(define-model procedural-params
  (sgp :seed (77 0) :esc t :ul t :alpha 0.3 :egs 0.4 :dat 0.04 :do-not-harvest imaginal :v t)
  (chunk-type base (state go) (count 0))
  (chunk-type (task (:include base)) (limit 6) mark)
  (chunk-type note text)
  (define-chunks (go) (stop) (seen))
  (add-dm (g isa task))
  (goal-focus g)

  (p note
     =goal> isa task state go count 0
     ==>
     +imaginal> isa note text seen)

  (p slow
     =goal> isa task state go count =c limit =l
     =imaginal> isa note text seen
     !eval! (< =c =l)
     ==>
     !bind! =n (+ =c 1)
     !eval! (trigger-reward 5)
     =goal> count =n)

  (p quick
     =goal> isa task state go count =c limit =l
     =imaginal> isa note text seen
     !eval! (< =c =l)
     ==>
     !bind! =n (+ =c 1)
     =goal> count =n mark =n)

  (p finish
     =goal> isa task state go count =l limit =l mark =m
     =imaginal> isa note text seen
     ==>
     !output! (count =l last quick at =m imaginal kept)
     =goal> state stop)

  (spp slow :at 0.1)
  (spp quick :reward 1))
