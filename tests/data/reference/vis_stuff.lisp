;; Vision: stuffing by set-visloc-default (the command, then a request), :overstuff-visual-location,
;; :unstuff-visual-location after a time, features arriving later (!eval!), re-encoding when a
;; feature appears where attention rests on nothing, :auto-attend, assign-finst and
;; :randomize-time varying the attention latency (seeded).
(clear-all)
(define-model vis-stuff
  (sgp :v t :trace-detail high :overstuff-visual-location t :unstuff-visual-location 0.3 :randomize-time t
       :seed (11 0) :visual-finst-span 0.4 :auto-attend t)
  (chunk-type goal state)
  (chunk-type spot screen-x screen-y distance)
  (define-chunks (wait) (blank) (appear) (seen) (auto) (fin) (stop) (dot) (star)
    (nowhere isa spot screen-x 400 screen-y 400 distance 1080))
  (add-dm (g isa goal state wait))
  (goal-focus g)
  (set-visloc-default kind oval :attended nil)
  (add-visicon-features '(isa (visual-location text) screen-x 10 screen-y 10 value (text "a"))
                        '(isa (visual-location oval) screen-x 60 screen-y 10)
                        '(isa (visual-location oval) screen-x 20 screen-y 50))
  (p wait
     =goal> state wait
     ?visual-location> buffer unrequested
     ==>
     !eval! (add-visicon-features '(isa (visual-location oval) screen-x 5 screen-y 5))
     =goal> state blank)
  (p look-at-nothing
     =goal> state blank
     =visual-location> screen-x =x
     ?visual> state free
     ==>
     !output! (overstuffed =x)
     +visual> cmd move-attention screen-pos nowhere
     =goal> state appear)
  (p appear
     =goal> state appear
     ?visual> state error
     ==>
     !eval! (add-visicon-features '(screen-x 400 screen-y 400 kind star))
     =goal> state seen)
  (p seen
     =goal> state seen
     =visual> kind star
     ==>
     !output! (appeared)
     +visual-location> set-visloc-default t kind text
     =goal> state auto)
  (p auto
     =goal> state auto
     =visual-location> value text
     ==>
     !output! (text stuffed)
     +visual-location> screen-x 60
     =goal> state fin)
  (p fin
     =goal> state fin
     =visual> oval t
     ?visual> state free
     ==>
     +visual> cmd assign-finst object =visual
     =goal> state stop)
  (p stop
     =goal> state stop
     ?visual> state free
     ==>
     !output! (done)
     -goal>))
