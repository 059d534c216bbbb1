;; Vision: a production with a +visual> request holds the display from its selection until its
;; request (ACT-R's module warning): features it adds as it fires are shown only after the
;; request, and a production without one lets them show at once.
(clear-all)
(define-model vis-lock
  (sgp :v t :trace-detail high)
  (chunk-type goal state)
  (define-chunks (attend) (more) (stop) (dot) (star))
  (add-dm (g isa goal state attend))
  (goal-focus g)
  (add-visicon-features '(screen-x 10 screen-y 10 kind dot))
  (p attend
     =goal> state attend
     =visual-location>
     ?visual> state free
     ==>
     !eval! (add-visicon-features '(screen-x 50 screen-y 50 kind star))
     +visual> cmd move-attention screen-pos =visual-location
     =goal> state more)
  (p more
     =goal> state more
     =visual> kind dot
     ==>
     !eval! (add-visicon-features '(screen-x 90 screen-y 90 kind star))
     =goal> state stop))
