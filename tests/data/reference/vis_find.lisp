;; Vision: features added in the model, the visual-location buffer stuffed (screen-x lowest
;; :attended new) and unstuffed after :visual-onset-span, a request with screen-x highest,
;; attention moved there and the object (an oval, then text) entering the visual buffer.
(clear-all)
(define-model vis-find
  (sgp :v t :trace-detail high)
  (chunk-type goal state)
  (define-chunks (find) (attend) (read) (again) (done))
  (add-dm (g isa goal state find))
  (goal-focus g)
  (add-visicon-features '(isa (visual-location text) screen-x 50 screen-y 20 value (text "b") width 10 height 12)
                        '(isa (visual-location text) screen-x 10 screen-y 30 value (text "a") color red)
                        '(isa (visual-location oval) screen-x 100 screen-y 100 width 20 height 20))
  (p find
     =goal> state find
     ?visual-location> buffer empty
     ==>
     +visual-location> screen-x highest
     =goal> state attend)
  (p attend
     =goal> state attend
     =visual-location>
     ?visual> state free
     ==>
     +visual> cmd move-attention screen-pos =visual-location
     =goal> state read)
  (p read-oval
     =goal> state read
     =visual> oval t
     ==>
     +visual-location> kind text color red
     =goal> state again)
  (p attend-text
     =goal> state again
     =visual-location>
     ?visual> state free
     ==>
     +visual> cmd move-attention screen-pos =visual-location
     =goal> state done)
  (p read-text
     =goal> state done
     =visual> value =v
     ==>
     !output! (=v)
     -goal>))
