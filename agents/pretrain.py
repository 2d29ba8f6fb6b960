"""Recipes of the agents: ``python -m agents.pretrain [NAME ...]`` (re)trains them into
``agents/pretrained/<env>/<agent>/`` (one after the other, one core each; run two processes with
different names to use both cores), or, for a recipe of several seeds, into ``out/<env>/<agent>``
(two seeds at a time). ``NAME`` is ``<env>/<agent>``, e.g. ``Puma560Tracking-v0/residual_sac``; no
name trains the shipped ones. Recipes that were tried and did not learn enough to ship stay here,
with ``not_shipped`` saying what they reached, so that anyone with a larger budget can pick them up.

A recipe is a ``stewart-gym train`` command, and trains as that command would: :func:`options`
gives its :func:`agents.training_request.training_request` keywords, which :func:`request` checks
into the trainer's config and :func:`agents.training_request.run_training` trains, the two calls
the command makes; :func:`command` writes the same keywords as the command's arguments, which the
log shows before each run (``[pretrain] stewart-gym train ...``).
"""

from __future__ import annotations

import sys
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from agents.hyperparameters import HYPERPARAMS_DIR
from agents.loading import PRETRAINED_DIR
from agents.training_request import TrainingRequest, run_training, training_request
from stewart_gym.scenarios import SCENARIOS
from stewart_gym.validation import ConfigurationError


@dataclass(frozen=True)
class Recipe:
    env: str
    agent: str
    algorithm: str
    timesteps: int
    residual: str | None = None
    scenarios: tuple[str, ...] = ("nominal",)
    seed: int = 0
    actor_warmup: int = 0
    eval_every: int = 10_000
    #: the hyperparameter file, relative to ``agents/hyperparams`` (None: the algorithm's default)
    hyperparams: str | None = None
    #: None for a shipped agent; else why it is not shipped (what the last training reached)
    not_shipped: str | None = None
    #: a pure agent's imitation start: the baseline cloned into the actor, and the labelled steps
    imitate: str | None = None
    imitation_steps: int = 30_000
    #: ``"benchmark"``: scenario magnitudes and tasks drawn from the training distribution
    #: (:mod:`stewart_gym.protocols`)
    protocol: str = "paper"
    #: several training seeds (two at a time) into ``out/<env>/<agent>``; then ship the median with
    #: ``python -m agents.seed_selection out/<env>/<agent> <env> <agent>``
    seeds: tuple[int, ...] = ()
    residual_scale: float | None = None


WARMUP = 10_000
_PLATFORM_RESIDUAL = "its evaluation return fell below its baseline's after the warm-up and never recovered"

RECIPES: tuple[Recipe, ...] = (
    Recipe(
        "StewartPosture-v0", "ppo", "PPO", 1_000_000, eval_every=50_000,
        not_shipped="shipped as ppo until the benchmark protocol, withdrawn: on 20 drawn tasks a "
        "scenario 188.5 mm [144.9, 232.5] nominal, falling in 55 % of the nominal episodes and in "
        "every one under disturbance (the still platform 297 mm, fl_lqr 0.0795)",
    ),
    Recipe(
        "Puma560Tracking-v0", "residual_sac", "SAC", 60_000, "computed_torque", ("uncertainty",),
        not_shipped="shipped as residual_sac until the benchmark protocol, withdrawn: trained on the "
        "paper's 0.87 rad start under uncertainty, 133.7 mrad [126.7, 141.1] on 20 drawn nominal "
        "tasks against computed_torque's 2.77 [2.1, 3.44], and it fell in one disturbance episode",
    ),
    Recipe(
        "StewartPosture-v0", "residual_td3", "TD3", 100_000, "fl_lqr", ("uncertainty",), actor_warmup=WARMUP,
        not_shipped="shipped as residual_td3 until the benchmark protocol, withdrawn: trained on the "
        "circle under uncertainty (0.249 mm there against joint_pid's 0.458), 2.64 mm [2.58, 2.70] on "
        "20 drawn nominal tasks against fl_lqr's 0.0795 [0.045, 0.119], worse in every scenario",
    ),
    Recipe(
        "StewartServo-v0", "residual_td3", "TD3", 100_000, "servo_ik", actor_warmup=WARMUP, eval_every=5_000,
        not_shipped="shipped as residual_td3 until the benchmark protocol, withdrawn: trained on the "
        "paper's task in nominal, 0.292 mm [0.215, 0.371] on 20 drawn nominal tasks against "
        "servo_ik's 0.118 [0.087, 0.154], worse in every scenario",
    ),
    Recipe(
        "StewartVibration-v0", "sac_default_task", "SAC", 150_000, actor_warmup=WARMUP,
        not_shipped="shipped as sac until the benchmark protocol, withdrawn with the retrained one "
        "below: one seed on the default excitation in nominal only, 0.155 m/s² [0.12, 0.228] on 20 "
        "drawn nominal tasks against iff's 0.138 [0.117, 0.184], but 5.29 under disturbance (iff "
        "2.7) and 3.96 under uncertainty, worse than the passive platform's 1.09",
    ),
    # the isolator's pure agent on the benchmark protocol's training distribution, the four
    # scenarios mixed, one seed (not the env's headline agent, which is residual_ppo)
    Recipe(
        "StewartVibration-v0", "sac", "SAC", 150_000, scenarios=SCENARIOS, actor_warmup=WARMUP,
        protocol="benchmark",
        not_shipped="withdrawn: no evaluation on the training distribution beat its start (862.0, "
        "the untrained actor, which is the passive platform: 0.914 m/s² on 20 drawn nominal test "
        "tasks); 603-735 from 20k to 150k steps; its final network 0.278 [0.224, 0.335] nominal "
        "against iff's 0.159 [0.129, 0.19], and worse than passive under disturbance (8.99 against "
        "6.65) and uncertainty (2.52 against 1.2), its forces at the 25 N span",
    ),
    Recipe(
        "StewartVibration-v0", "residual_ppo_uncertainty", "PPO", 150_000, "iff", ("uncertainty",),
        eval_every=10_000, hyperparams="residual_ppo_linear.yml",
        not_shipped="shipped as residual_ppo until the benchmark protocol, replaced by the five seeds "
        "below: trained on the paper's excitation under uncertainty only, it stayed within iff's "
        "intervals on the benchmark protocol (0.154 m/s² [0.126, 0.184] nominal against 0.159)",
    ),
    Recipe(
        "StewartPneumatic-v0", "residual_ppo_circle", "PPO", 150_000, "smc", ("uncertainty",),
        eval_every=10_000, hyperparams="residual_ppo_linear.yml",
        not_shipped="shipped as residual_ppo until the benchmark protocol, withdrawn: trained on the "
        "circle under uncertainty, 9.4 mm there against smc's 12.9, but on drawn tasks under "
        "uncertainty it fell in 5 of 5 episodes (smc 5.5-13 mm)",
    ),
    # on the training distribution, its scenario magnitudes drawn too, five seeds; the median
    # seed's final network ships (every seed's best evaluation was its start, smc itself: 2686.2,
    # one seed 2686.4 at 10k steps). The correction spans 10 % of the valve range: at 25 % (the
    # earlier agent's span, trained on fixed magnitudes) the same training failed the residual bar
    # and was not shipped, its median seed's final network 10.98 mm on six drawn uncertainty
    # episodes against the top of smc's interval, 10.51 (tests/test_agents.py,
    # holds_its_baseline), and seed 2 falling in 3 of 20 drawn uncertainty test episodes
    Recipe(
        "StewartPneumatic-v0", "residual_ppo", "PPO", 100_000, "smc", SCENARIOS,
        eval_every=10_000, hyperparams="residual_ppo_linear.yml", protocol="benchmark",
        seeds=(0, 1, 2, 3, 4), residual_scale=0.1,
    ),
    # on the benchmark protocol's training distribution (its scenario magnitudes drawn too), five
    # seeds; the median seed's final network ships (every seed's best evaluation was its start,
    # backstepping itself: 2908.4, and 2807-2897 after it; on fixed magnitudes it had been 2986.5
    # and 2827-2966)
    Recipe(
        "StewartHydraulic-v0", "residual_ppo", "PPO", 100_000, "backstepping", SCENARIOS,
        eval_every=10_000, protocol="benchmark", seeds=(0, 1, 2, 3, 4), residual_scale=0.05,
    ),
    # the benchmark protocol's headline residuals: five seeds each on the training distribution,
    # the four scenarios mixed; the median seed ships
    Recipe(
        "StewartPosture-v0", "residual_ppo", "PPO", 100_000, "fl_lqr", SCENARIOS,
        eval_every=10_000, protocol="benchmark", seeds=(0, 1, 2, 3, 4), residual_scale=0.01,
        not_shipped="four seeds of 100k steps and one stopped at 40k: every evaluation on the "
        "training distribution fell from the start, fl_lqr itself (2773.6), to 2611-2730 at the first "
        "10k steps and never came back; the trainer's selection keeps the start, which is fl_lqr",
    ),
    Recipe(
        "StewartServo-v0", "residual_ppo", "PPO", 60_000, "servo_ik", SCENARIOS,
        eval_every=10_000, protocol="benchmark", seeds=(0, 1, 2, 3, 4), residual_scale=0.01,
        hyperparams="attempts/servo_residual_ppo_benchmark.yml",
        not_shipped="stopped after two seeds' 30k steps (the session's cores ran out): their "
        "evaluations fell from the start, servo_ik itself (2901.7), to 2760-2871, as the posture "
        "residual's did",
    ),
    Recipe(
        "Puma560Tracking-v0", "residual_ppo_computed_torque", "PPO", 40_000, "computed_torque", SCENARIOS,
        eval_every=10_000, protocol="benchmark", seeds=(0, 1, 2, 3, 4), residual_scale=0.02,
        not_shipped="five seeds of 40k steps: every evaluation fell from the start, computed_torque "
        "itself (831.1), to 814.8-817.8 at 40k; the median seed's final network (seed 3, by the "
        "training-split score) on 8 drawn test tasks: 7.43 mrad [5.93, 8.76] nominal against "
        "computed_torque's 2.98 [2.12, 3.84], worse beyond the interval, 72.1 [54.9, 89.2] against "
        "78.1 [61.3, 92.8] under disturbance, level in the other two scenarios "
        "(docs/attempts/Puma560Tracking-v0/residual_ppo_benchmark_seed*)",
    ),
    # the PUMA's agent: a correction on pd_gravity started by cloning computed_torque's difference
    # from it (40k DAgger steps), then PPO, five seeds on the training distribution; the median ships
    Recipe(
        "Puma560Tracking-v0", "residual_ppo", "PPO", 20_000, "pd_gravity", SCENARIOS, eval_every=10_000,
        hyperparams="puma/residual_ppo_pd_gravity.yml", imitate="computed_torque", imitation_steps=40_000,
        protocol="benchmark", seeds=(0, 1, 2, 3, 4),
    ),
    Recipe(
        "Puma560Tracking-v0", "residual_ppo_pd_gravity_rl", "PPO", 60_000, "pd_gravity", SCENARIOS,
        eval_every=10_000, protocol="benchmark", hyperparams="attempts/puma_residual_ppo_pd_gravity_rl.yml",
        not_shipped="PPO alone on pd_gravity, a quarter of the torque range, 128x128, log_std_init -1; "
        "stopped at 30k steps: the evaluation return went from pd_gravity's 677.8 to 679.0 (the "
        "180 mrad lag sits on the reward's wide kernel, whose slope is small; "
        "docs/attempts/Puma560Tracking-v0/residual_ppo_pd_gravity_rl)",
    ),
    Recipe(
        "Puma560Tracking-v0", "residual_td3_benchmark", "TD3", 60_000, "computed_torque", SCENARIOS,
        actor_warmup=WARMUP, protocol="benchmark", seeds=(0, 1, 2, 3, 4),
        hyperparams="attempts/puma_residual_td3_benchmark.yml",
        not_shipped="the servo residual's TD3 settings (correction_cost 1, 5 % of the torque span) on the "
        "training distribution; stopped after seed 0's 44k steps: the evaluation fell from the start, "
        "computed_torque itself (831.1), to 702-711 at the first actor updates, as residual PPO's did "
        "(docs/attempts/Puma560Tracking-v0/residual_td3_benchmark_seed0)",
    ),
    Recipe(
        "StewartVibration-v0", "residual_ppo", "PPO", 150_000, "iff", SCENARIOS,
        eval_every=10_000, hyperparams="residual_ppo_linear.yml", protocol="benchmark",
        seeds=(0, 1, 2, 3, 4),
    ),
    Recipe(
        "StewartHydraulic-v0", "residual_ppo_circle", "PPO", 300_000, "backstepping", SCENARIOS,
        eval_every=20_000,
        not_shipped="shipped as residual_ppo until the benchmark protocol, withdrawn: trained on the "
        "circle alone, 0.0238 mm there against backstepping's 0.177, but 0.411 on random references",
    ),
    Recipe(
        "StewartPosture-v0", "leg_residual_ppo", "PPO", 400_000, "smc_observer", SCENARIOS, eval_every=20_000,
        hyperparams="output_feedback/posture_leg_residual_ppo.yml",
        not_shipped="shipped as leg_residual_ppo until the benchmark protocol, withdrawn: on 20 drawn "
        "tasks a scenario 1.27 mm [0.52, 2.04] nominal against smc_observer's 0.045 [0.027, 0.207], "
        "worse beyond the interval in every scenario but disturbance (2.49 against 14.0)",
    ),
    Recipe(
        "StewartMotionCueing-v0", "residual_ppo", "PPO", 400_000, "optimal_washout", eval_every=20_000,
        hyperparams="cueing/residual_ppo.yml",
        not_shipped="1-2 % better than optimal_washout on the longitudinal maneuvers (braking step 0.414 "
        "against 0.418 m/s²), tied on the lateral ones: short of the 10 % a shipped residual must gain",
    ),
    # pure RL on the rates of the platform command (Scheidel et al. 2024's action design), from
    # scratch; none beat the still platform's 5244.8 (the braking step's evaluation return)
    *(
        Recipe(
            "StewartMotionCueing-v0", name, algorithm, steps, eval_every=25_000,
            hyperparams=f"cueing/{name}.yml", not_shipped=reached,
        )
        for name, algorithm, steps, reached in (
            ("ppo_rates_guard", "PPO", 800_000, "800k steps, 38 min: evaluation returns 4962-5224, the "
             "best evaluation the untrained start"),
            ("sac_rates", "SAC", 300_000, "stopped at 175k steps: evaluation returns 4229-5084; the "
             "policy parks the command at the stroke guard (1.43 m/s² against the still platform's 1.02, "
             "with false sway cues)"),
            ("sac_rates_long", "SAC", 300_000, "gamma 0.995; stopped at 100k steps: evaluation returns "
             "4238-4669"),
            ("ppo_rates", "PPO", 700_000, "run before the env's stroke guard; stopped at 225k steps: "
             "evaluation returns 5156-5235 (it learned to keep still)"),
            ("ppo_rates_wide", "PPO", 700_000, "run before the env's stroke guard; stopped at 175k steps: "
             "evaluation returns 1444-5119, three of seven ended at a stroke limit"),
        )
    ),
    # pure networks cloned from a paper controller (DAgger, agents/imitation.py), then PPO
    Recipe(
        "StewartPosture-v0", "bc_ppo_one_seed", "PPO", 200_000, scenarios=SCENARIOS, eval_every=20_000,
        hyperparams="imitation/posture_bc_ppo.yml", imitate="fl_lqr", imitation_steps=40_000,
        not_shipped="shipped as bc_ppo until the five seeds below: one seed on the paper's tasks "
        "drawn at random, 0.0998 mm [0.084, 0.142] nominal on the benchmark protocol (RL kept none "
        "better than the clone in 204k steps)",
    ),
    # the headline pure agents on the benchmark protocol's training distribution, five seeds each
    # (two at a time), the four scenarios mixed; the median seed ships (posture, retrained on drawn
    # scenario magnitudes too: every seed's best evaluation was its clone, 2637.4-2683.7, and PPO
    # fell to 2467-2593 by 100k steps; selection RMSE 1.50-1.58 mm, the median seed 4)
    Recipe(
        "StewartPosture-v0", "bc_ppo", "PPO", 100_000, scenarios=SCENARIOS, eval_every=20_000,
        hyperparams="imitation/posture_bc_ppo.yml", imitate="fl_lqr", imitation_steps=40_000,
        protocol="benchmark", seeds=(0, 1, 2, 3, 4),
    ),
    Recipe(
        "StewartPosture-v0", "leg_bc_ppo_paper_magnitudes", "PPO", 120_000, scenarios=SCENARIOS,
        eval_every=20_000, hyperparams="imitation/posture_leg_bc_ppo.yml", imitate="fl_lqr",
        imitation_steps=40_000,
        not_shipped="shipped as leg_bc_ppo until the retrained one below: one seed on the paper's "
        "tasks drawn at random with the paper's scenario magnitudes, 0.161 mm [0.152, 0.19] on 20 "
        "drawn nominal tasks against fl_lqr's 0.0463 [0.03, 0.1] (RL kept none better than the clone)",
    ),
    # the sensor-only clone on the benchmark protocol's training distribution (scenario magnitudes
    # drawn too), one seed: the bc_ppo recipe above on the leg sensors (not a headline agent); its
    # best evaluation was its clone (2703.5), PPO fell to 2518 by 100k steps; 0.118 mm [0.103,
    # 0.153] on 20 drawn nominal test tasks
    Recipe(
        "StewartPosture-v0", "leg_bc_ppo", "PPO", 100_000, scenarios=SCENARIOS, eval_every=20_000,
        hyperparams="imitation/posture_leg_bc_ppo.yml", imitate="fl_lqr", imitation_steps=40_000,
        protocol="benchmark",
    ),
    Recipe(
        "StewartServo-v0", "bc_ppo_one_seed", "PPO", 300_000, eval_every=10_000,
        hyperparams="imitation/servo_bc_ppo.yml", imitate="servo_ik",
        not_shipped="shipped as bc_ppo until the five seeds below: one seed on the paper's task in "
        "nominal, 1.12 mm [0.709, 1.6] on 20 drawn nominal tasks against servo_ik's 0.108 [0.0699, 0.156] "
        "(P 0 in every scenario)",
    ),
    # (servo, retrained on drawn scenario magnitudes too: selection RMSE 0.67-1.03 mm, the median
    # seed 0; seed 3 died at a training env's first step after its first draw was rejected, which
    # Gymnasium's passive checker did not survive (agents/wrappers.py, TRAINING_ENV_CHECKER), and
    # was rerun alone with the same command and --seeds 3)
    Recipe(
        "StewartServo-v0", "bc_ppo", "PPO", 100_000, scenarios=SCENARIOS, eval_every=20_000,
        hyperparams="imitation/servo_bc_ppo_benchmark.yml", imitate="servo_ik", imitation_steps=40_000,
        protocol="benchmark", seeds=(0, 1, 2, 3, 4),
    ),
    Recipe(
        "Puma560Tracking-v0", "bc_ppo", "PPO", 200_000, scenarios=SCENARIOS, eval_every=20_000,
        hyperparams="imitation/puma_bc_ppo.yml", imitate="computed_torque", imitation_steps=40_000,
        not_shipped="shipped as bc_ppo until the benchmark protocol, withdrawn: on 20 drawn tasks a "
        "scenario 874 mrad [789, 943] nominal, falling in 85 % of the nominal episodes "
        "(computed_torque 2.77 mrad, the still arm 956)",
    ),
    # the electric platform's agents, five seeds each on the benchmark protocol's training
    # distribution, the four scenarios mixed; the median seed ships
    Recipe(
        "StewartElectric-v0", "bc_ppo", "PPO", 120_000, scenarios=SCENARIOS, eval_every=20_000,
        hyperparams="imitation/electric_bc_ppo.yml", imitate="fl_lqr", imitation_steps=40_000,
        protocol="benchmark", seeds=(0, 1, 2, 3, 4),
        not_shipped="the drive cascade cloned (40k DAgger steps) then PPO: on 20 drawn test tasks a "
        "scenario, 20.8 mm [15.4, 29.7] nominal over seeds x episodes against fl_lqr's 0.0375 and "
        "joint_pid's 0.0145 (the still platform 264), and the median seed fell in 1 of 20 nominal "
        "episodes (docs/attempts/StewartElectric-v0/bc_ppo_seed*); a voltage error of 1 % of the bus "
        "moves a leg at 7.6 mm/s, which the clone's error makes millimetres",
    ),
    Recipe(
        "StewartElectric-v0", "residual_ppo", "PPO", 60_000, "joint_pid", SCENARIOS, eval_every=10_000,
        protocol="benchmark", seeds=(0, 1, 2, 3, 4), residual_scale=0.01,
    ),
    Recipe(
        "StewartMotionCueing-v0", "bc_ppo_one_seed", "PPO", 200_000, scenarios=SCENARIOS, eval_every=20_000,
        hyperparams="imitation/cueing_bc_ppo.yml", imitate="fuzzy_washout", imitation_steps=40_000,
        not_shipped="shipped as bc_ppo until the five seeds below: one seed on the paper's maneuvers "
        "drawn at random, 2.27 [1.79, 4.13] nominal on the benchmark protocol's combined perceived error",
    ),
    # (cueing, retrained on drawn scenario magnitudes too: PPO raised every seed's evaluation by
    # 1.5-14 of 5175-5204, best at 40k-60k steps; selection error 3.34-3.43, the median seed 2; the
    # seeds trained on fixed magnitudes had been 2.23 nominal on drawn tasks, P 0.40)
    Recipe(
        "StewartMotionCueing-v0", "bc_ppo", "PPO", 100_000, scenarios=SCENARIOS,
        eval_every=20_000, hyperparams="imitation/cueing_bc_ppo.yml", imitate="fuzzy_washout",
        imitation_steps=40_000, protocol="benchmark", seeds=(0, 1, 2, 3, 4),
    ),
    Recipe(
        "StewartMotionCueing-v0", "bc_ppo_free", "PPO", 300_000, scenarios=SCENARIOS, eval_every=20_000,
        hyperparams="imitation/cueing_bc_ppo_free.yml", imitate="fuzzy_washout", imitation_steps=40_000,
        not_shipped="best evaluation 5471.5 at 60k steps against the clone's 5466.3: 1 % better on the "
        "braking step it was selected on (0.383 m/s² against bc_ppo's 0.387), 6-22 % worse on the "
        "other maneuvers (slalom 1.72 against 1.42)",
    ),
    Recipe(
        "StewartPneumatic-v0", "bc_ppo_paper", "PPO", 200_000, scenarios=SCENARIOS, eval_every=20_000,
        hyperparams="imitation/pneumatic_bc_ppo.yml", imitate="smc", imitation_steps=40_000,
        not_shipped="shipped as bc_ppo until the benchmark protocol, withdrawn: on drawn tasks 22-36 "
        "mm in three of five nominal episodes (smc 1-6 mm, the still platform 29-83) with a fall, "
        "20-31 mm under uncertainty (smc 5-13): near the still platform off the paper's circle",
    ),
    Recipe(
        "Puma560Tracking-v0", "td3", "TD3", 200_000, actor_warmup=WARMUP,
        not_shipped="the first pure agent that moved the arm: 541 mrad in every scenario, no failure, "
        "from the gravity-hold prior's 866; short of the shipping bar of half zero's 1000 mrad "
        "(trained under g = 9.81; a 300k-step rerun under standard gravity peaked at 555.5 against "
        "584.0, docs/attempts/Puma560Tracking-v0/td3_300k; seeds 1 and 2 never passed the prior in "
        "180k steps, td3_seed1, td3_seed2)",
    ),
    Recipe(
        "StewartVibration-v0", "residual_sac", "SAC", 150_000, "iff", ("disturbance",), actor_warmup=WARMUP,
        not_shipped="stopped at 80k steps: evaluation return 826-848 against iff's own 938 (disturbance)",
    ),
    Recipe(
        "StewartPosture-v0", "sac", "SAC", 150_000, actor_warmup=WARMUP,
        not_shipped="never stabilised the open-loop-unstable platform: best evaluation was the holding prior",
    ),
    Recipe(
        "StewartPosture-v0", "residual_sac", "SAC", 60_000, "fl_lqr", ("uncertainty",), actor_warmup=WARMUP,
        not_shipped=_PLATFORM_RESIDUAL,
    ),
    Recipe(
        "StewartServo-v0", "sac", "SAC", 150_000, actor_warmup=WARMUP,
        not_shipped="not trained to the end: SAC, TD3 and PPO runs of 30-70k steps never outlived the prior",
    ),
    Recipe(
        "StewartServo-v0", "residual_sac", "SAC", 60_000, "fl_lqr", ("uncertainty",), actor_warmup=WARMUP,
        not_shipped=_PLATFORM_RESIDUAL,
    ),
    Recipe(
        "Puma560Tracking-v0", "sac", "SAC", 120_000, actor_warmup=WARMUP,
        not_shipped="best evaluation 546.7 against the gravity-hold prior's 543.6: it did not learn to move",
    ),
    # tried in the second session; their hyperparameter files are in agents/hyperparams/attempts/
    Recipe(
        "StewartServo-v0", "residual_td3_on_servo_ik", "TD3", 80_000, "servo_ik", actor_warmup=30_000,
        eval_every=5_000, hyperparams="attempts/servo_residual_td3_on_servo_ik.yml",
        not_shipped="20k uniform-random steps and a 30k critic warm-up first; stopped at 60k: the return "
        "fell from servo_ik's 2684 to 2196 at the first actor updates, rose to 2447, fell to 2157",
    ),
    Recipe(
        "StewartServo-v0", "residual_td3_cost_0.2", "TD3", 100_000, "servo_ik", actor_warmup=WARMUP,
        eval_every=5_000, hyperparams="attempts/servo_residual_td3_cost_0.2.yml",
        not_shipped="stopped at 55k steps: below servo_ik's 2684 after the first actor updates (2116), "
        "climbing (2467), where the shipped cost of 1 had passed it at 35k",
    ),
    Recipe(
        "StewartServo-v0", "residual_td3_on_fl_lqr", "TD3", 100_000, "fl_lqr", ("uncertainty",),
        actor_warmup=WARMUP, hyperparams="attempts/servo_residual_td3_on_fl_lqr.yml",
        not_shipped="best evaluation was fl_lqr's own 2351 (uncertainty); the runs fell to 1832-2336",
    ),
    Recipe(
        "StewartServo-v0", "td3", "TD3", 150_000, actor_warmup=WARMUP,
        hyperparams="attempts/servo_td3_angle.yml",
        not_shipped="angle mode: fell from the holding prior's 2277 to 2156-2182 and stayed there",
    ),
    Recipe(
        "StewartServo-v0", "ppo", "PPO", 1_000_000, eval_every=50_000,
        hyperparams="attempts/servo_ppo_angle.yml",
        not_shipped="angle mode, stopped at 150k steps: evaluation return 1776-1812 against the prior's 2277",
    ),
    Recipe(
        "Puma560Tracking-v0", "td3_first", "TD3", 100_000, actor_warmup=WARMUP,
        hyperparams="attempts/puma_td3.yml",
        not_shipped="stopped at 50k steps: the arm diverged in every evaluation after the actor moved",
    ),
    Recipe(
        "Puma560Tracking-v0", "sac_wide", "SAC", 100_000, actor_warmup=30_000,
        hyperparams="attempts/puma_sac.yml",
        not_shipped="20k uniform-random steps first; best evaluation the gravity-hold prior's 543.6, the "
        "runs after the actor moved diverged in 4 of 7 evaluations",
    ),
    Recipe(
        "Puma560Tracking-v0", "td3_cost", "TD3", 100_000, actor_warmup=WARMUP,
        hyperparams="attempts/puma_td3_cost.yml",
        not_shipped="scale 0.5 and correction_cost 0.2; stopped at 30k steps: diverged in every "
        "evaluation after the actor moved, like the runs without the cost",
    ),
    Recipe(
        "StewartVibration-v0", "residual_td3", "TD3", 100_000, "iff", ("uncertainty",), actor_warmup=WARMUP,
        hyperparams="attempts/vibration_residual_td3.yml",
        not_shipped="stopped at 80k steps: evaluation return 932-954 against iff's own 992.6 (uncertainty)",
    ),
    Recipe(
        "StewartPosture-v0", "residual_ppo_sde", "PPO", 300_000, "fl_lqr", ("uncertainty",),
        eval_every=20_000, hyperparams="attempts/posture_residual_ppo_sde.yml",
        not_shipped="stopped at 40k steps: the deterministic return drifted from 2530 to 2337",
    ),
    # tried in the third session
    Recipe(
        "StewartVibration-v0", "residual_td3_cost", "TD3", 100_000, "iff", ("uncertainty",),
        actor_warmup=WARMUP, hyperparams="attempts/vibration_residual_td3_cost.yml",
        not_shipped="correction_cost 1 (what made the servo residual learn): evaluation return 948-957 "
        "against iff's own 992.6 (uncertainty) from the first actor updates to 100k steps",
    ),
    Recipe(
        "Puma560Tracking-v0", "ppo_error_cost", "PPO", 400_000, eval_every=20_000,
        hyperparams="attempts/puma_ppo_error_cost.yml",
        not_shipped="error_cost 0.08; stopped at 140k steps: the deterministic return stayed at the "
        "gravity-hold prior's 543.6 (541.7-543.6), the arm never moved to the set point",
    ),
    Recipe(
        "StewartServo-v0", "td3_angle_error_cost", "TD3", 150_000, actor_warmup=WARMUP,
        hyperparams="attempts/servo_td3_angle_error_cost.yml",
        not_shipped="angle mode, error_cost 0.08; stopped at 80k steps: fell from the holding prior's "
        "2277 to 1527 at the first actor updates and stayed near 1600",
    ),
    Recipe(
        "StewartServo-v0", "td3_angle_costs", "TD3", 150_000, actor_warmup=WARMUP,
        hyperparams="attempts/servo_td3_angle_costs.yml",
        not_shipped="angle mode, error_cost 0.08 and correction_cost 0.3; stopped at 45k steps near "
        "1600: its corrections (rms 0.5-0.75 of the span) are uncorrelated with the ones servo_ik "
        "needs (rms 0.24-0.38, correlation 0.1 or less), 18.5 mm of tracking error",
    ),
    Recipe(
        "Puma560Tracking-v0", "td3_full_scale", "TD3", 200_000, actor_warmup=WARMUP,
        hyperparams="attempts/puma_td3_full_scale.yml",
        not_shipped="the td3 recipe at full torque scale: return 585.2 (as td3's 584.0) but 690.8 mrad "
        "with overshoots to 1.45 rad, and a third of the noise episodes fail",
    ),
    Recipe(
        "StewartServo-v0", "td3_angle_wide_noise", "TD3", 100_000, actor_warmup=WARMUP,
        hyperparams="attempts/servo_td3_angle_wide_noise.yml",
        not_shipped="angle mode, exploration noise 0.3 and error_cost 0.08: fell from the prior's 2277 "
        "to 1582-1635 like the narrow-noise runs",
    ),
    # tried in the fourth session: the isolator residual, six ways, none above iff
    *(
        Recipe(
            "StewartVibration-v0", name, "TD3", 100_000, "iff", ("uncertainty",), actor_warmup=WARMUP,
            hyperparams=f"attempts/vibration_{name}.yml", not_shipped=reached,
        )
        for name, reached in (
            ("residual_td3_gamma_0.8", "a critic horizon of 5 steps (gamma 0.8); stopped at 50k steps: "
             "936-954 against iff's 992.6 from the first actor updates"),
            ("residual_td3_gamma_0.9", "gamma 0.9; stopped at 50k steps: 936-968 against iff's 992.6"),
            ("residual_td3_wide_noise", "exploration noise 0.3; stopped at 40k steps: 954-963 against 992.6"),
            ("residual_td3_1n", "a 1 N correction (scale 0.002), noise 0.1; stopped at 40k steps: 960-967 "
             "against 992.6 (white noise of 0.5 N alone on iff's forces costs 107 of return: the angular "
             "kernel punishes any force variation)"),
            ("residual_td3_linear", "reward_angular weighted 0.1 in training and selection; stopped at "
             "80k steps: 752-763 against iff's 769.6 on that reward"),
            ("residual_td3_linear_only", "reward_angular weighted 0, a 10 N correction, correction_cost "
             "0.2; stopped at 80k steps: 732-744 against iff's 744.9 on that reward"),
        )
    ),
    # tried in the fifth session
    Recipe(
        "StewartPneumatic-v0", "residual_td3", "TD3", 100_000, "smc", ("uncertainty",), actor_warmup=WARMUP,
        not_shipped="stopped at 70k steps: 1014 (every episode failed at 20k) to 2228 against smc's own "
        "2269.6 (uncertainty)",
    ),
    Recipe(
        "StewartPneumatic-v0", "residual_ppo_2pc", "PPO", 150_000, "smc", ("uncertainty",),
        eval_every=10_000,
        hyperparams="attempts/pneumatic_residual_ppo_2pc.yml",
        not_shipped="a 2 % span: best 2275.1 against smc's 2269.6 (uncertainty), the same tracking "
        "(13.0 mm against 12.9): the span cannot move smc's steady offset",
    ),
    Recipe(
        "StewartPneumatic-v0", "residual_ppo_30pc", "PPO", 150_000, "smc", ("uncertainty",),
        eval_every=10_000,
        hyperparams="attempts/pneumatic_residual_ppo_30pc.yml",
        not_shipped="a 30 % span: best 2278.3 against smc's 2269.6 (uncertainty), gained on orientation "
        "and lost on position (13.2 mm against 12.9)",
    ),
    Recipe(
        "StewartPneumatic-v0", "residual_td3_all_scenarios", "TD3", 100_000, "smc", SCENARIOS,
        actor_warmup=WARMUP, hyperparams="residual_td3.yml",
        not_shipped="the four scenarios mixed, under the first reward kernels (1 mm, 0.1 deg): the best "
        "evaluation was smc's own 2042.3 (the start); 2004-2041 from the first actor updates to 100k steps",
    ),
    Recipe(
        "StewartVibration-v0", "residual_ppo_600k", "PPO", 600_000, "iff", ("uncertainty",),
        eval_every=20_000, hyperparams="residual_ppo_linear.yml",
        not_shipped="the shipped residual_ppo trained 600k steps: return 745.9 (150k: 745.4), 0.227 / 2.42 / "
        "0.284 m/s² in nominal / disturbance / uncertainty, but 0.421 under sensor noise (iff 0.230): the "
        "larger gains feed back the noisy accelerations",
    ),
    Recipe(
        "StewartVibration-v0", "residual_td3_on_pid_force", "TD3", 100_000, "pid_force", ("uncertainty",),
        actor_warmup=WARMUP, hyperparams="attempts/vibration_residual_td3_on_pid_force.yml",
        not_shipped="the servo recipe (correction_cost 1) on pid_force; stopped at 60k steps: 951-966 "
        "against pid_force's 986.1 from the first actor updates",
    ),
    Recipe(
        "Puma560Tracking-v0", "bc_ppo_nominal", "PPO", 300_000, eval_every=10_000,
        hyperparams="imitation/puma_bc_ppo.yml", imitate="computed_torque",
        not_shipped="the shipped bc_ppo trained on nominal only: best 747.1 at 190k steps (clone 718.6), "
        "270.8 mrad in nominal but it fell in every disturbance and uncertainty episode",
    ),
    Recipe(
        "StewartPosture-v0", "leg_residual_td3", "TD3", 150_000, "joint_pid", ("uncertainty",),
        actor_warmup=20_000, hyperparams="attempts/posture_leg_residual_td3.yml",
        not_shipped="observation=leg_lengths, ±5 % of the leg forces on joint_pid, correction_cost 0.5; "
        "stopped at 108k steps: 2787.3 (joint_pid) fell to 2244 at the first actor updates and "
        "recovered to 2578-2664 only; with randomized tasks on three scenarios and no warm-up, it "
        "stayed at 2755 through 50k steps",
    ),
    # pure networks cloned from a paper controller (agents/imitation.py), then TD3: every run lost
    # the clone at the first actor updates
    *(
        Recipe(
            f"{env}-v0", name, "TD3", steps, actor_warmup=20_000, eval_every=5_000,
            hyperparams=f"attempts/{prefix}_{name}.yml", imitate=teacher, not_shipped=reached,
        )
        for env, prefix, teacher, steps, name, reached in (
            ("StewartServo", "servo", "servo_ik", 100_000, "bc_td3", "the clone scored 2655.9 (servo_ik "
             "2684); stopped at 50k steps: 1148-1490 after the first actor updates"),
            ("StewartServo", "servo", "servo_ik", 100_000, "bc_td3_cost20", "imitation_cost 20; stopped at "
             "30k steps: 1802-1826 after the first actor updates"),
            ("StewartServo", "servo", "servo_ik", 100_000, "bc_td3_slow", "the actor at 1e-5; stopped at "
             "30k steps: 1709-1722 after the first actor updates (Adam's normalised steps add up: 2500 "
             "updates move every weight by up to 0.025)"),
            ("Puma560Tracking", "puma", "computed_torque", 60_000, "bc_td3", "the clone scored 741.8 "
             "(computed_torque through the interface 874.9); stopped at 25k steps: the arm diverged at "
             "the first actor updates"),
            ("Puma560Tracking", "puma", "computed_torque", 60_000, "bc_td3_cost5", "imitation_cost 5; "
             "stopped at 30k steps: 741.8 fell to 598-649"),
        )
    ),
    # sb3-contrib's CrossQ (the contrib extra), pure RL: a 200k-step run stopped by its 25-minute budget
    # at 33k steps (22 steps/s on a loaded machine), best evaluation 1803.7 at 30k against ppo's
    # 1738.4 at 1M; shipped for its position error on the paper protocol (25 mm against ppo's 74, no
    # fall under uncertainty) with a worse tilt (2.5 deg against 0.78) and higher force peaks (855 N
    # against 544)
    Recipe(
        "StewartPosture-v0", "crossq", "CrossQ", 33_000, eval_every=10_000,
        hyperparams="pure/posture_crossq.yml",
        not_shipped="shipped as crossq until the benchmark protocol, withdrawn: on 20 drawn tasks a "
        "scenario 43.9 mm [32.9, 58.3] nominal, falling in 5 % of the nominal episodes and 90 % "
        "under disturbance (the still platform 297 mm, fl_lqr 0.0795)",
    ),
    # CrossQ, pure RL, where no pure agent ships (the crossq.yml entries), 17 minutes of one core each
    Recipe(
        "StewartServo-v0", "crossq", "CrossQ", 80_000, eval_every=10_000,
        not_shipped="stopped at 61k steps: it fell in every evaluation episode (returns 66-124, 36-70 "
        "steps; training episodes end at the linkage singularity), the holding prior's 123.9 included",
    ),
    Recipe(
        "Puma560Tracking-v0", "crossq", "CrossQ", 80_000, eval_every=10_000,
        not_shipped="stopped at 60k steps: best evaluation 544.2 at 50k, the holding prior's 543.6 "
        "(g(q) alone); between, falls (93.6 at 40k) and 518-541 without falls; bc_ppo is far above it",
    ),
)  # fmt: skip
SHIPPED: tuple[Recipe, ...] = tuple(r for r in RECIPES if r.not_shipped is None)

#: the ``stewart-gym train`` option of each :func:`~agents.training_request.training_request`
#: keyword a recipe sets
OPTIONS: dict[str, str] = {
    "algorithm": "--algo", "timesteps": "--timesteps", "seed": "--seed", "seeds": "--seeds",
    "workers": "--workers", "out": "--out", "scenarios": "--scenarios", "eval_every": "--eval-every",
    "protocol": "--protocol", "residual_scale": "--residual-scale", "residual": "--residual",
    "actor_warmup": "--actor-warmup", "hyperparams": "--hyperparams", "imitate": "--imitate",
    "imitation_steps": "--imitation-steps",
}  # fmt: skip


def out_folder(recipe: Recipe) -> Path:
    """Where a recipe's agent goes: ``out/<env>/<agent>`` (its ``seed_<k>`` folders) for several
    seeds, else ``agents/pretrained/<env>/<agent>``."""
    return (
        Path("out") / recipe.env / recipe.agent
        if recipe.seeds
        else PRETRAINED_DIR / recipe.env / recipe.agent
    )


def options(recipe: Recipe, out: str | Path | None = None) -> dict[str, Any]:
    """The :func:`~agents.training_request.training_request` keywords of a recipe, in the order
    its command gives them; the ones it leaves out keep the command's defaults. ``out`` replaces
    :func:`out_folder` (a test's temporary folder)."""
    found: dict[str, Any] = {
        "algorithm": recipe.algorithm,
        "timesteps": recipe.timesteps,
        "seed": recipe.seed,
    }
    if recipe.seeds:
        found |= {"seeds": recipe.seeds, "workers": 2}
    found |= {
        "out": str(out_folder(recipe) if out is None else out),
        "scenarios": recipe.scenarios,
        "eval_every": recipe.eval_every,
        "protocol": recipe.protocol,
    }
    if recipe.residual_scale is not None:
        found["residual_scale"] = recipe.residual_scale
    if recipe.residual:
        found["residual"] = recipe.residual
    if recipe.actor_warmup:
        found["actor_warmup"] = recipe.actor_warmup
    if recipe.hyperparams:
        found["hyperparams"] = str(HYPERPARAMS_DIR / recipe.hyperparams)
    if recipe.imitate:
        found |= {"imitate": recipe.imitate, "imitation_steps": recipe.imitation_steps}
    return found


def command(recipe: Recipe, out: str | Path | None = None) -> list[str]:
    """The ``stewart-gym train`` arguments of a recipe: its :func:`options` as the command's."""
    args = ["train", recipe.env]
    for key, value in options(recipe, out).items():
        args += [OPTIONS[key], ",".join(map(str, value)) if isinstance(value, tuple) else str(value)]
    return args


def request(recipe: Recipe, out: str | Path | None = None) -> TrainingRequest:
    """The checked training request of a recipe, what ``stewart-gym`` builds from its
    :func:`command` (:class:`~stewart_gym.validation.ConfigurationError` naming the option)."""
    return training_request(recipe.env, **options(recipe, out))


def announce(recipe: Recipe) -> None:
    """Print the recipe's equivalent command to the log (stderr)."""
    print(f"[pretrain] stewart-gym {' '.join(command(recipe))}", file=sys.stderr, flush=True)


def main(argv: list[str] | None = None) -> int:
    names = argv if argv is not None else sys.argv[1:]
    known = {f"{r.env}/{r.agent}": r for r in RECIPES}
    unknown = [n for n in names if n not in known]
    if unknown:
        print(f"unknown recipes {unknown}; known: {', '.join(known)}", file=sys.stderr)
        return 2
    for recipe in [known[n] for n in names] if names else SHIPPED:
        announce(recipe)
        try:
            code = run_training(request(recipe))
        except ConfigurationError as error:
            print(f"[pretrain] error: {error}", file=sys.stderr)
            return 2
        if code:
            return code
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
