; A model that extends a library nobody ships.
(define-model counter (:extends no-such-library)
  (sgp :esc t))
(define-model other (:extends))
