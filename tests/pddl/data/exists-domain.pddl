(define (domain keys)
  (:requirements :typing :existential-preconditions)
  (:types key door)
  (:predicates (have ?k - key) (lying ?k - key) (fits ?k - key ?d - door) (open ?d - door))
  (:action take
    :parameters (?k - key)
    :precondition (lying ?k)
    :effect (and (have ?k) (not (lying ?k))))
  (:action unlock
    :parameters (?d - door)
    :precondition (exists (?k - key) (and (have ?k) (fits ?k ?d)))
    :effect (open ?d)))
