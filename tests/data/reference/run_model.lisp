;; The driver the reference traces were printed with: load a model, run it for some seconds.
(defun run-model (path seconds)
  (load-act-r-model path)
  (run seconds))
