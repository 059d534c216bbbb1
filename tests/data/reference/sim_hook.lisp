;; :sim-hook with a function of the model's own and :cache-sim-hook-results: sizes are similar
;; by their distance; the second request for 4 finds its similarities in the cache.
(clear-all)
(defvar *hook-calls* 0)
(defun size-sim (a b)
  (setq *hook-calls* (+ *hook-calls* 1))
  (if (and (numberp a) (numberp b))
      (/ (abs (- a b)) -10.0)
      nil))
(define-model sim-hook
  (sgp :esc t :mp 2 :rt -5 :lf 0.1 :sim-hook size-sim :cache-sim-hook-results t :trace-detail high)
  (chunk-type item size label)
  (chunk-type probe want then state)
  (add-dm (tiny isa chunk) (mid isa chunk) (huge isa chunk) (ask isa chunk) (got isa chunk)
          (s1 isa item size 1 label tiny) (s5 isa item size 5 label mid) (s9 isa item size 9 label huge)
          (g isa probe want 4 then 4 state ask))
  (goal-focus g)
  (p ask
     =goal> isa probe want =w state ask
   ==>
     =goal> state got
     +retrieval> isa item size =w)
  (p got-next
     =goal> isa probe state got then =t
     =retrieval> label =l
   ==>
     !output! (=l)
     =goal> want =t then nil state ask)
  (p got-last
     =goal> isa probe state got then nil
     =retrieval> label =l
   ==>
     !output! (=l)
     -goal>))
