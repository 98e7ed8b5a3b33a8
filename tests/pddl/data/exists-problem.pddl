; Optimal cost 2: take k3, unlock door1.
(define (problem keys-1)
  (:domain keys)
  (:objects k1 k2 k3 - key door1 - door)
  (:init (lying k1) (lying k3) (fits k2 door1) (fits k3 door1))
  (:goal (open door1)))
