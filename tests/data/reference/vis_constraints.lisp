;; Vision: visual-location requests with each constraint — < > <= >= and - on screen-x/y,
;; lowest, value, kind, color, width, size, distance, :attended nil/t/new, current,
;; :nearest current / current-y / a location chunk / clockwise about :center, and a failure.
(clear-all)
(define-model vis-constraints
  (sgp :v t :trace-detail high :unstuff-visual-location nil :seed (42 0))
  (chunk-type goal state)
  (chunk-type spot screen-x screen-y distance)
  (define-chunks (s1) (s2) (s3) (s4) (s5) (s6) (s7) (s8) (s9) (s10) (s11) (s12) (s13) (s14) (done) (square)
    (there isa spot screen-x 300 screen-y 300) (mid isa spot screen-x 150 screen-y 150))
  (add-dm (g isa goal state s1))
  (goal-focus g)
  (add-visicon-features '(isa (visual-location text) screen-x 50 screen-y 20 value (text "b") width 10 height 12)
                        '(isa (visual-location text) screen-x 10 screen-y 30 value (text "a") color red)
                        '(isa (visual-location oval) screen-x 100 screen-y 100 width 20 height 20 color blue)
                        '(isa (visual-location text) screen-x 200 screen-y 40 value (text "c") distance 900)
                        '(screen-x 250 screen-y 250 kind square color red width 40 height 40)
                        '(isa (visual-location oval) screen-x 120 screen-y 180 color green))
  (p s1
     =goal> state s1
     ==>
     +visual-location> > screen-x 20 < screen-y 25
     =goal> state s2)
  (p s2
     =goal> state s2
     =visual-location> screen-x =x screen-y =y
     ==>
     !output! (s2 =x =y)
     +visual-location> >= screen-x 100 <= screen-x 200 - kind oval
     =goal> state s3)
  (p s3
     =goal> state s3
     =visual-location> screen-x =x screen-y =y
     ==>
     !output! (s3 =x =y)
     +visual-location> kind oval screen-y lowest
     =goal> state s4)
  (p s4
     =goal> state s4
     =visual-location> screen-x =x screen-y =y
     ?visual> state free
     ==>
     !output! (s4 =x =y)
     +visual> cmd move-attention screen-pos =visual-location
     =goal> state s5)
  (p s5
     =goal> state s5
     =visual> color =c
     ==>
     !output! (s5 =c)
     +visual-location> :attended nil color red
     =goal> state s6)
  (p s6
     =goal> state s6
     =visual-location> screen-x =x
     ==>
     !output! (s6 =x)
     +visual-location> :attended t
     =goal> state s7)
  (p s7
     =goal> state s7
     =visual-location> screen-x =x screen-y =y
     ==>
     !output! (s7 =x =y)
     +visual-location> :nearest current kind text
     =goal> state s8)
  (p s8
     =goal> state s8
     =visual-location> screen-x =x screen-y =y
     ==>
     !output! (s8 =x =y)
     +visual-location> :nearest there
     =goal> state s9)
  (p s9
     =goal> state s9
     =visual-location> screen-x =x screen-y =y size =s
     ==>
     !output! (s9 =x =y =s)
     +visual-location> :nearest current-y - screen-x current
     =goal> state s10)
  (p s10
     =goal> state s10
     =visual-location> screen-x =x screen-y =y
     ==>
     !output! (s10 =x =y)
     +visual-location> :nearest clockwise :center mid
     =goal> state s11)
  (p s11
     =goal> state s11
     =visual-location> screen-x =x screen-y =y
     ==>
     !output! (s11 =x =y)
     +visual-location> value "c" distance 900
     =goal> state s12)
  (p s12
     =goal> state s12
     =visual-location> screen-x =x distance =d
     ==>
     !output! (s12 =x =d)
     +visual-location> > size 1.0 width 40
     =goal> state s13)
  (p s13
     =goal> state s13
     =visual-location> screen-x =x size =s
     ==>
     !output! (s13 =x =s)
     +visual-location> kind oval color red
     =goal> state s14)
  (p s14
     =goal> state s14
     ?visual-location> buffer failure state error
     ==>
     !output! (failed)
     +visual-location> :attended nil screen-x highest
     =goal> state done)
  (p done
     =goal> state done
     =visual-location> screen-x =x
     ?visual-location> attended nil
     ==>
     !output! (done =x)
     -goal>))
