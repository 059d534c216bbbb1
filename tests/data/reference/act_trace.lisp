;; The activation trace (:act t): base-level learning (:bll, :ol nil) with references from
;; merged retrievals, spreading from the goal (:mas, :ga), partial matching (:mp, similarities)
;; and seeded transient and permanent noise, for every chunk a request scores. A production
;; naming =goal makes ACT-R copy the goal buffer's chunk (G-0) instead of reusing GOAL-CHUNK0.
(clear-all)
(define-model act-trace
  (sgp :seed (4 7) :esc t :bll 0.5 :ol nil :blc 0.3 :mas 2.0 :ga 1.0 :mp 1.2 :ans 0.25 :pas 0.1
       :rt -3 :v t :act t)
  (chunk-type pair word meaning)
  (chunk-type probe key state)
  (define-chunks (dog) (cat) (cow) (animal) (pet) (farm) (ask) (again) (done))
  (add-dm
   (p1 isa pair word dog meaning pet)
   (p2 isa pair word cat meaning pet)
   (p3 isa pair word cow meaning farm)
   (g isa probe key dog state ask))
  (set-similarities (dog cat -0.3) (cat cow -0.7))
  (goal-focus g)

  (p ask
     =goal> isa probe key =w state ask
     ==>
     +retrieval> isa pair word =w
     =goal> state again)

  (p again
     =goal> isa probe state again
     =retrieval> isa pair meaning =m
     ==>
     !output! (meaning =m)
     -retrieval>
     +retrieval> isa pair - word cow meaning pet
     =goal> state done)

  (p failed
     =goal> isa probe state again
     ?retrieval> buffer failure
     ==>
     !output! (nothing in =goal)
     =goal> state done))
