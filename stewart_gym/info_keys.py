"""The ``info`` vocabulary: every key an env's ``step``/``reset`` info may hold, written down once.

Every env reports under these names only (``tests/test_env_contract.py`` checks each env's keys
against :data:`INFO_KEYS` and against its class's ``info_keys``), and the evaluation harness and
the plots read these names. Conventions: SI units; an error is *measured minus reference*
(``p - p_ref``, ``q - q_d``, rotation vector of ``R R_refᵀ``) of the true state, not the sensed
one; vectors are world-axis for Cartesian quantities and per joint (or leg) otherwise; a plural
``joint_*`` or ``leg_*`` key is one value per joint or leg.

| key | unit | meaning | envs |
|---|---|---|---|
| ``time`` | s | ``step_count * control_dt`` | all |
| ``termination`` | - | None, or the failure that ends the episode | all |
| ``reward_<term>`` | - | one term of the reward, which is their sum | all |
| ``position_error`` | m | platform p - p_ref | pose envs |
| ``orientation_error`` | rad | rotation vector of R R_refᵀ | pose envs |
| ``position`` | m | platform position | pose envs |
| ``rpy`` | rad | platform roll, pitch, yaw (fixed axes) | pose envs |
| ``quaternion`` | - | platform unit quaternion, scalar first | servo |
| ``reference_position`` | m | reference position | pose envs |
| ``reference_rpy`` | rad | reference roll, pitch, yaw | pose envs |
| ``loop_closure_gap`` | m | largest gap of the closed-chain constraints | platforms |
| ``leg_forces`` | N | axial force each leg actuator applies | leg platforms, vibration |
| ``motor_currents`` | A | armature current of each electric leg's motor | electric |
| ``chamber_pressures_p`` | Pa | absolute pressure of each leg's extend chamber | pneumatic |
| ``chamber_pressures_n`` | Pa | absolute pressure of each leg's retract chamber | pneumatic |
| ``chamber_pressures_a`` | Pa | gauge pressure of each hydraulic leg's cap chamber | hydraulic |
| ``chamber_pressures_b`` | Pa | gauge pressure of each hydraulic leg's rod chamber | hydraulic |
| ``joint_torques`` | N m | torque each actuated joint receives (servo shafts, PUMA joints) | servo, PUMA |
| ``servo_angles`` | rad | servo arm angles (0 = horizontal) | servo |
| ``joint_error`` | rad | q - q_d | PUMA |
| ``joint_positions`` | rad | true joint angles q | PUMA |
| ``joint_velocities`` | rad/s | true joint rates | PUMA |
| ``measured_joint_positions`` | rad | the joint angles the sensors report | PUMA |
| ``reference_joint_positions`` | rad | q_d | PUMA |
| ``reference_joint_velocities`` | rad/s | q̇_d | PUMA |
| ``sensor_forces`` | N | leg force sensor readings (preload included) | vibration |
| ``leg_deformations`` | m | leg spring deflections from rest | vibration |
| ``payload_acceleration`` | m/s² | payload linear acceleration | vibration |
| ``payload_angular_velocity`` | rad/s | payload angular rate | vibration |
| ``payload_offset`` | m | payload position relative to the base frame's rest pose | vibration |
| ``payload_rpy`` | rad | payload roll, pitch, yaw | vibration |
| ``vehicle_specific_force`` | m/s² | vehicle's specific force f = a - g, vehicle axes | cueing |
| ``vehicle_angular_velocity`` | rad/s | the vehicle's angular velocity, vehicle axes | cueing |
| ``simulator_specific_force`` | m/s² | specific force at the occupant's head, head axes | cueing |
| ``simulator_angular_velocity`` | rad/s | angular velocity of the occupant's head, head axes | cueing |
| ``sensation_error`` | m/s², rad/s | perceived vehicle minus perceived simulator (f, then ω) | cueing |
| ``cueing_signals`` | mixed | t, perceived vehicle (6), perceived simulator (6), stroke use | cueing |
| ``platform_offset`` | m | platform displacement from its neutral pose | cueing |
| ``platform_rpy`` | rad | platform roll, pitch, yaw | cueing |
| ``stroke_use`` | - | each leg's distance from mid-stroke over half the stroke | cueing |
| ``base_acceleration`` | m/s² | base (shaker) linear acceleration | vibration |
| ``isolation_accelerations`` | m/s² | payload then base acceleration, the metrics' input | vibration |
"""

from __future__ import annotations

from collections.abc import Iterable

#: key -> (unit, meaning), parsed from the table above so that the table is the single source
INFO_KEYS: dict[str, tuple[str, str]] = {}
for _line in (__doc__ or "").splitlines():
    _cells = [c.strip() for c in _line.strip().strip("|").split("|")]
    if len(_cells) == 4 and _cells[0].startswith("``") and "<" not in _cells[0]:
        INFO_KEYS[_cells[0].strip("`")] = (_cells[1], _cells[2])
del _line, _cells

#: keys every env reports at every step
COMMON_KEYS: tuple[str, ...] = ("time", "termination")


def undocumented(keys: Iterable[str]) -> list[str]:
    """The keys of ``keys`` that are neither in :data:`INFO_KEYS` nor a ``reward_*`` term."""
    return [k for k in keys if k not in INFO_KEYS and not k.startswith("reward_")]
