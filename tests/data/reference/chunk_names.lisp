;; Chunks made by name alone, as ACT-R's define-chunks and add-dm take them: (define-chunks a b)
;; makes chunks with no slots, (add-dm x y) puts such chunks into memory; a retrieval by an empty
;; request finds one of them.
(clear-all)
(define-model chunk-names
  (sgp :v t :trace-detail high :esc t :rt -10)
  (chunk-type step state)
  (define-chunks start counting done)
  (add-dm alpha beta)
  (add-dm (g isa step state start))
  (goal-focus g)

  (p begin
     =goal> isa step state start
     ==>
     =goal> state counting
     +retrieval> :recently-retrieved nil)

  (p found
     =goal> isa step state counting
     =retrieval>
     ==>
     !output! (found =retrieval)
     =goal> state done))
