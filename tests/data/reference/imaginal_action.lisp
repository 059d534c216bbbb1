;; The imaginal-action buffer: a simple action whose function gives a chunk (copied into the
;; imaginal buffer after :imaginal-delay, the buffer cleared at once), one that gives nothing
;; (the error state), a generic action (the module busy until the set-imaginal-free it names),
;; and a simple action isa simple-action whose function gives slots and values (a new chunk; as
;; in ACT-R 7.27 the module stays busy after it).
(clear-all)
(defun pick-fact () 'f1)
(defun make-pair () '(isa pair a 3 b 4))
(defun give-nothing () nil)
(define-model imaginal-action
  (sgp :v t :trace-detail high)
  (chunk-type goal state)
  (chunk-type pair a b)
  (define-chunks (one) (two) (three) (four) (five) (six) (seven))
  (add-dm (g isa goal state one) (f1 isa pair a 1 b 2))
  (goal-focus g)
  (p one
     =goal> state one
     ==>
     +imaginal> isa pair a 0 b 0
     =goal> state two)
  (p two
     =goal> state two
     =imaginal> a 0
     ?imaginal-action> state free
     ==>
     +imaginal-action> action pick-fact simple t
     =goal> state three)
  (p three
     =goal> state three
     =imaginal> a 1 b =b
     ?imaginal> state free
     ==>
     !output! (b =b)
     +imaginal-action> action give-nothing simple t
     =goal> state four)
  (p four
     =goal> state four
     ?imaginal> state error
     ==>
     +imaginal-action> action "set-imaginal-free"
     =goal> state five)
  (p five
     =goal> state five
     ?imaginal-action> state free
     ==>
     +imaginal-action> isa simple-action action make-pair
     =goal> state six)
  (p six
     =goal> state six
     =imaginal> a 3 b =b
     ?imaginal> state busy
     ==>
     !output! (b =b still busy)
     -goal>))
