;; Vision: a location chunk merged into an equal one in declarative memory. The visual-location
;; buffer's copy of a feature is cleared (by the +visual> that harvests it) and merges into the
;; copy of an earlier, equal feature from a scene since deleted; the merged chunk stands for the
;; new feature (ACT-R's visicon-entry and visual-tstamp extensions merge), so attending it encodes
;; that feature without a random choice between it and its twin at the same place; the draws that
;; follow (act-r-random from !bind!) stay in step with Lisp's.
(clear-all)
(define-model vis-merge-scene
  (sgp :v t :trace-detail high :seed (11 3))
  (chunk-type goal state n)
  (define-chunks (find) (attend) (again) (stop))
  (add-dm (g isa goal state find n 0))
  (goal-focus g)
  (p find
     =goal> state find
     ==>
     +visual-location> kind box
     =goal> state attend)
  (p attend
     =goal> state attend
     =visual-location>
     ?visual> state free
     ==>
     +visual> cmd move-attention screen-pos =visual-location
     =goal> state again)
  (p new-scene
     =goal> state again n 0
     =visual> value =v
     ==>
     !bind! =r (act-r-random 1000)
     !output! (saw =v draw =r)
     !eval! (delete-all-visicon-features)
     !eval! (add-visicon-features '(screen-x 50 screen-y 60 kind box value box width 20 height 20)
                                  '(screen-x 50 screen-y 60 kind box value box width 20 height 20))
     =goal> state find n 1)
  (p done
     =goal> state again n 1
     =visual> value =v
     ==>
     !bind! =r (act-r-random 1000)
     !output! (saw =v draw =r)
     -goal>))
(add-visicon-features '(screen-x 50 screen-y 60 kind box value box width 20 height 20))
