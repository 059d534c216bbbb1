;; :cst prints an isa request with the slot values its type gives: cmd of vision's
;; move-attention and of the manual module's move-cursor and click-mouse, and a retrieval
;; request's chunk-type default (a slot the request tests keeps its test).
(clear-all)
(define-model cst-requests
  (sgp :v t :cst t)
  (chunk-type goal state)
  (chunk-type fact (kind box) (size 2) name)
  (define-chunks (a) (b) (c) (big))
  (add-dm (g isa goal state a) (f1 isa fact kind box size 3 name big))
  (goal-focus g)
  (p find
     =goal> state a
     ==>
     +visual-location> kind box
     +retrieval> isa fact size 3
     =goal> state b)
  (p move
     =goal> state b
     =visual-location>
     ?visual> state free
     ?manual> state free
     ==>
     +visual> isa move-attention screen-pos =visual-location
     +manual> isa move-cursor loc =visual-location
     =goal> state c)
  (p click
     =goal> state c
     ?manual> state free
     ==>
     +manual> isa click-mouse
     -goal>))
(add-visicon-features '(screen-x 50 screen-y 60 kind box value box width 20 height 20))
