; SPDX-License-Identifier: Apache-2.0
; Derived predicates (issue 16): reachability by a recursive rule, its negation one stratum up,
; a derived precondition and a derived effect condition. The short way to g passes the trap.
(define (domain roads)
  (:requirements :strips :typing :derived-predicates :negative-preconditions
                 :conditional-effects :equality :quantified-preconditions)
  (:types place)
  (:constants home - place)
  (:predicates (road ?a ?b - place) (open ?a ?b - place) (trap ?p - place)
               (goal-place ?p - place) (reachable ?p - place) (cut-off ?p - place)
               (done) (safe))
  (:derived (reachable ?p - place)
    (or (= ?p home) (exists (?q - place) (and (reachable ?q) (open ?q ?p)))))
  (:derived (cut-off ?p) (not (reachable ?p)))
  (:action open-road :parameters (?a ?b - place)
    :precondition (and (road ?a ?b) (reachable ?a) (not (open ?a ?b)))
    :effect (open ?a ?b))
  (:action celebrate :parameters (?p - place)
    :precondition (and (goal-place ?p) (reachable ?p))
    :effect (and (done)
                 (when (forall (?t - place) (imply (trap ?t) (cut-off ?t))) (safe)))))
