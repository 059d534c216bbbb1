;; Spreading activation (:mas) from the goal (:ga) and imaginal (:imaginal-activation)
;; buffers, fans of different sizes, negative Sji kept (:nsji warn), with transient noise.
(clear-all)
(define-model spreading-warn
  (sgp :seed (5 2) :esc t :mas 1.6 :ga 1.0 :imaginal-activation 2.0 :nsji warn :ans 0.1 :rt -5 :v t)
  (chunk-type link person place)
  (chunk-type probe person place state)
  (chunk-type cue place)
  (define-chunks (hippie) (lawyer) (captain) (park) (church) (bank) (ask) (asked) (done))
  (add-dm
   (l1 isa link person hippie place park)
   (l2 isa link person hippie place church)
   (l3 isa link person hippie place bank)
   (l4 isa link person lawyer place park)
   (l5 isa link person captain place bank)
   (g isa probe person hippie place bank state ask))
  (goal-focus g)

  (p imagine
     =goal> isa probe place =pl state ask
     ?imaginal> buffer empty state free
     ==>
     +imaginal> isa cue place =pl)

  (p ask
     =goal> isa probe person =p state ask
     =imaginal> isa cue place =pl
     ==>
     +retrieval> isa link person =p
     =goal> state asked)

  (p answer
     =goal> isa probe state asked
     =retrieval> isa link place =x
     ==>
     !output! (found =x)
     =goal> state done))
