;; The first conflict resolution comes with the reset, as in ACT-R 7.27: a model whose buffers
;; all start empty still resolves once, at 0.
(clear-all)
(define-model first-resolution
  (sgp :v t :trace-detail high)
  (chunk-type a b)
  (p step =goal> isa a b 1 ==> =goal> b 2))
