;; noise_recent under partial matching (:mp 1): the recently retrieved chunks newest mark first.
(clear-all)
(define-model noise-recent-partial
  (sgp :seed (3 0) :mp 1 :esc t :ans 0.5 :rt -5 :v t :declarative-num-finsts 5 :declarative-finst-span 10)
  (chunk-type item kind)
  (chunk-type count n)
  (define-chunks (tool))
  (add-dm (a isa item kind tool) (b isa item kind tool) (c isa item kind tool) (d isa item kind tool)
          (g isa count n 8))
  (goal-focus g)
  (p fresh
     =goal> isa count n =n
     > n 4
     ?retrieval> state free
     ==>
     !bind! =m (- =n 1)
     +retrieval> isa item kind tool :recently-retrieved nil
     =goal> n =m)
  (p again
     =goal> isa count n =n
     <= n 4
     > n 0
     ?retrieval> state free
     ==>
     !bind! =m (- =n 1)
     +retrieval> isa item kind tool :recently-retrieved t
     =goal> n =m)
  (p got
     ?goal> buffer full
     =retrieval> isa item kind tool
     ==>
     !output! (got =retrieval)
     -retrieval>))
