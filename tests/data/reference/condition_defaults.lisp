;; Conditions written isa a chunk-type with default slot values test those values too (ACT-R 7.27
;; builds a condition's spec as a request's): a chunk lacking the default does not match, a test of
;; the slot (here for nil) replaces the default, a negated test of a value keeps it beside (so
;; default-beside-negation never matches the unflagged goal).
(clear-all)
(define-model condition-defaults
  (sgp :v t)
  (chunk-type step state)
  (chunk-type (flagged (:include step)) (flag t))
  (define-chunks (a) (b) (c) (d))
  (add-dm (g isa step state a))
  (p flag-nil-instead
     =goal> isa flagged state a flag nil
   ==>
     =goal> state b)
  (p needs-the-default
     =goal> isa flagged state a
   ==>
     =goal> state d)
  (p plain
     =goal> state b
   ==>
     =goal> state c flag t)
  (p default-beside-negation
     =goal> isa flagged state b - flag c
   ==>
     =goal> state d)
  (p now-flagged
     =goal> isa flagged state c
   ==>
     =goal> state d)
  (goal-focus g))
