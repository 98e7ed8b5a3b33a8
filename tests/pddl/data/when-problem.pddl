; A 3-bit counter from 0 to 6 = binary 110: optimal cost 6 increments.
(define (problem counter-6)
  (:domain counter)
  (:init)
  (:goal (and (not (b0)) (b1) (b2))))
