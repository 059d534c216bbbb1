;; set-buffer-chunk and goal-focus-fct at model definition, with chunks made on the spot and
;; declare-buffer-usage; a goal-focus of a name that is no chunk only warns.
(clear-all)
(define-model buffer-commands
  (sgp :esc t :trace-detail high)
  (chunk-type task state step)
  (chunk-type note kind)
  (declare-buffer-usage goal task :all)
  (declare-buffer-usage imaginal note kind)
  (add-dm (start isa chunk) (ready isa chunk) (first isa chunk) (second isa chunk))
  (goal-focus nothing-here)
  (goal-focus-fct (car (define-chunks (isa task state start step ready))))
  (set-buffer-chunk 'imaginal '(kind first))
  (p begin
     =goal> isa task state start step =s
     =imaginal> kind first
   ==>
     =goal> state =s
     =imaginal> kind second)
  (p finish
     =goal> isa task state ready
     =imaginal> kind second
   ==>
     !output! (finished)
     -goal>))
