;; Retrieval requests written isa a chunk-type with default slot values: the defaults join the
;; request (so isa response finds only responses), a test of the slot with a value or with nil
;; replaces its default, a negated test of a value leaves the default in.
(clear-all)
(define-model retrieval-defaults
  (sgp :v t :trace-detail high :esc t)
  (chunk-type task state)
  (chunk-type number word)
  (chunk-type response key (is-response t))
  (chunk-type (quick-response (:include response)) (speed fast))
  (define-chunks (start) (second) (third) (fourth) (fifth) (fast) (slow))
  (add-dm (three isa number word "3")
          (r-s isa response key "s")
          (r-d isa response key "d" is-response nil)
          (r-f isa quick-response key "f" speed slow)
          (r-j isa quick-response key "j")
          (g isa task state start))
  (set-base-levels (three 10) (r-s 5) (r-d 4) (r-f 3) (r-j 2))
  (p any-response
     =goal> state start
   ==>
     +retrieval> isa response
     =goal> state second)
  (p response-of-any-kind
     =goal> state second
     =retrieval>
   ==>
     !output! (got =retrieval)
     +retrieval> isa response
                 is-response nil
     =goal> state third)
  (p quick-one
     =goal> state third
     =retrieval>
   ==>
     !output! (got =retrieval)
     +retrieval> isa quick-response
     =goal> state fourth)
  (p not-s
     =goal> state fourth
     =retrieval>
   ==>
     !output! (got =retrieval)
     +retrieval> isa quick-response
               - key "j"
               - speed fast
     =goal> state fifth)
  (goal-focus g))
