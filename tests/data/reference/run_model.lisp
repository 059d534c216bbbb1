(defun run-model (path seconds)
  (load-act-r-model path)
  (run seconds))
