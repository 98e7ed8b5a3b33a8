; SPDX-License-Identifier: Apache-2.0
; TIAGo pick-and-place domain: the thesis's section 6.2 (actions pick, place, move_base,
; move_arm) in its "IK with base" form, the one the experiments of section 7 used.
;
; Types: the thesis declares its physical things as `object`, the PDDL root type, so its
; `forall (?obj - object ...)` also ranges over positions. Here physical things are `item`
; (cubes, cylinders, tables, shelves) and the things an item can rest on or hang from are
; `support` (items and the arm), which keeps every quantifier over physical things only.
;
; "IK with base": pick and place may move the base while solving inverse kinematics, so
; both end with the base at the constant `ik_base`, a pose created by the motion layer.
; The pose the base starts from must still be close to the reference object
; (base_close_to): when the whole-body IK from there hits the reference, inference
; falsifies that fact and samples a new base pose near the furniture.
(define (domain tiago)
  (:requirements :strips :typing :negative-preconditions :disjunctive-preconditions
                 :universal-preconditions)
  (:types support arm_pos base_pos - object
          item arm - support)
  (:constants up_pos - arm_pos
              ik_base - base_pos)
  (:predicates
    (base_path ?from ?to - base_pos)
    (arm_at ?p - arm_pos)
    (base_at ?b - base_pos)
    (free ?a - arm)
    (attached_to ?x - item ?y - support)
    (base_close_to ?x - item ?b - base_pos)
    (obj_at ?x - item ?p - arm_pos)
    (free_pos ?x - item ?p - arm_pos)
    (graspable ?x - item)
    (arm_conf ?p - arm_pos)
    (block ?blocker ?blocked - item ?blocker_pos ?blocked_pos - arm_pos))

  (:action pick
    :parameters (?grasp_obj ?ref_obj - item ?tool - arm
                 ?grasp_pos ?curr_arm_pos - arm_pos ?curr_base_pos - base_pos)
    :precondition (and (graspable ?grasp_obj)
                       (arm_at ?curr_arm_pos)
                       (base_at ?curr_base_pos)
                       (free ?tool)
                       (attached_to ?grasp_obj ?ref_obj)
                       (base_close_to ?ref_obj ?curr_base_pos)
                       (obj_at ?grasp_obj ?grasp_pos)
                       (forall (?obj - item ?pos - arm_pos)
                         (imply (and (attached_to ?obj ?ref_obj) (obj_at ?obj ?pos))
                                (not (block ?obj ?grasp_obj ?pos ?grasp_pos)))))
    :effect (and (attached_to ?grasp_obj ?tool)
                 (not (attached_to ?grasp_obj ?ref_obj))
                 (not (obj_at ?grasp_obj ?grasp_pos))
                 (not (free ?tool))
                 (not (arm_at ?curr_arm_pos)) (arm_at up_pos)
                 (not (base_at ?curr_base_pos)) (base_at ik_base)))

  (:action place
    :parameters (?grasp_obj ?ref_obj - item ?tool - arm
                 ?place_pos ?curr_arm_pos - arm_pos ?curr_base_pos - base_pos)
    :precondition (and (arm_at ?curr_arm_pos)
                       (base_at ?curr_base_pos)
                       (not (free ?tool))
                       (attached_to ?grasp_obj ?tool)
                       (base_close_to ?ref_obj ?curr_base_pos)
                       (free_pos ?ref_obj ?place_pos)
                       (forall (?obj - item ?pos - arm_pos)
                         (imply (and (attached_to ?obj ?ref_obj) (obj_at ?obj ?pos))
                                (and (not (block ?grasp_obj ?obj ?place_pos ?pos))
                                     (not (block ?obj ?grasp_obj ?pos ?place_pos))))))
    :effect (and (free ?tool)
                 (attached_to ?grasp_obj ?ref_obj)
                 (not (attached_to ?grasp_obj ?tool))
                 (obj_at ?grasp_obj ?place_pos)
                 (not (free_pos ?ref_obj ?place_pos))
                 (not (arm_at ?curr_arm_pos)) (arm_at up_pos)
                 (not (base_at ?curr_base_pos)) (base_at ik_base)))

  (:action move_base
    :parameters (?curr_pos ?next_pos - base_pos)
    :precondition (and (base_path ?curr_pos ?next_pos) (base_at ?curr_pos))
    :effect (and (base_at ?next_pos) (not (base_at ?curr_pos))))

  ; The thesis's move_arm has only (arm_at ?curr_pos) as precondition, which makes every
  ; arm_pos (each item's position) reachable for the arm and multiplies the ground pick and
  ; place actions by the number of positions. (arm_conf ?p) restricts it to the arm
  ; configurations (up_pos and the carrying poses); pick and place still start anywhere.
  (:action move_arm
    :parameters (?curr_pos ?next_pos - arm_pos)
    :precondition (and (arm_at ?curr_pos) (arm_conf ?next_pos))
    :effect (and (arm_at ?next_pos) (not (arm_at ?curr_pos)))))
