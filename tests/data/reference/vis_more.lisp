;; Vision: ties in stuffing broken by the seed, :nearest counterclockwise / current-x /
;; current-distance, lowest over features some of which lack the slot, a feature with its own
;; :x-slot/:y-slot, attention moved to a modified location chunk (the best feature chosen by
;; its slots and nearness) and to a location near a feature (within :visual-movement-tolerance),
;; the scene-change-value query, clear-scene-change, clear-all-finsts and a finst expiring.
(clear-all)
(define-model vis-more
  (sgp :v t :trace-detail high :seed (3 1) :visual-finst-span 0.3 :unstuff-visual-location nil)
  (chunk-type goal state)
  (chunk-type spot screen-x screen-y distance)
  (chunk-type marks wide)
  (define-chunks (s1) (s2) (s3) (s4) (s5) (s6) (s7) (s8) (s9) (stop) (dot) (star) (disk) (cube)
    (near isa spot screen-x 101 screen-y 99 distance 1080))
  (add-dm (g isa goal state s1))
  (goal-focus g)
  (add-visicon-features '(screen-x 20 screen-y 100 kind dot color red)
                        '(screen-x 20 screen-y 100 kind star color red)
                        '(screen-x 20 screen-y 100 kind disk color blue)
                        '(screen-x 100 screen-y 100 kind cube distance 500)
                        '(screen-x 200 screen-y 30 kind dot wide 3 color green)
                        '(:x-slot wide :y-slot screen-y wide 7 screen-y 300 screen-x 150 kind star))
  (p s1
     =goal> state s1
     =visual-location> kind =k
     ==>
     !output! (stuffed =k)
     +visual-location> kind dot wide lowest
     =goal> state s2)
  (p s2
     =goal> state s2
     =visual-location> screen-x =x
     ?visual> state free
     ==>
     !output! (lowest wide =x)
     +visual> cmd move-attention screen-pos near
     =goal> state s3)
  (p s3
     =goal> state s3
     =visual> kind =k
     ==>
     !output! (near =k)
     +visual-location> :nearest counterclockwise - kind cube
     =goal> state s4)
  (p s4
     =goal> state s4
     =visual-location> screen-x =x kind =k color =c
     ==>
     !output! (ccw =x =k =c)
     +visual-location> :nearest current-x - kind cube
     =goal> state s5)
  (p s5
     =goal> state s5
     =visual-location> screen-x =x kind =k
     ?visual> state free
     ==>
     !output! (current-x =x =k)
     =visual-location> color blue
     +visual> cmd move-attention screen-pos =visual-location
     =goal> state s6)
  (p s6
     =goal> state s6
     =visual> kind =k
     ?visual> scene-change-value 0.5
     ==>
     !output! (modified =k)
     +visual> cmd clear-scene-change
     =goal> state s7)
  (p s7
     =goal> state s7
     ?visual> state free - scene-change-value 0.5
     ==>
     +visual-location> :attended t :nearest current-distance
     =goal> state s8)
  (p s8
     =goal> state s8
     =visual-location> kind =k
     ?visual> state free
     ==>
     !output! (attended =k)
     +visual> cmd clear-all-finsts
     =goal> state s9)
  (p s9
     =goal> state s9
     ?visual> state free
     ==>
     +visual-location> :attended t
     =goal> state stop)
  (p stop
     =goal> state stop
     ?visual-location> buffer failure
     ==>
     !output! (no finsts)
     -goal>))
