;; Utility learning with the default :alpha (0.2, a single float in Lisp): its product with the
;; difference is a single-float product, so U(n) shows the last digit Lisp's arithmetic gives
;; (R(n) = 13.875 - 0.25 = 13.625 exactly, with :dat 0.25).
(clear-all)
(define-model utility-alpha
  (sgp :v t :esc t :ul t :ult t :dat 0.25)
  (chunk-type step state)
  (define-chunks (one) (two) (three))
  (add-dm (g isa step state one))
  (p first
     =goal> state one
   ==>
     =goal> state two)
  (p second
     =goal> state two
   ==>
     =goal> state three)
  (spp second :reward 13.875)
  (goal-focus g))
