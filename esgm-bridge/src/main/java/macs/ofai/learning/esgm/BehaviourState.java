package macs.ofai.learning.esgm;

import java.io.Serializable;

import macs.ofai.learning.data.types.Action;

/**
 * The state of the behaviour system as the ESGM reports it (spec 4.1.2, "the behaviour state
 * structures"): which behaviour the frame is about and whether it is being applied.
 *
 * <p>It exists only on the way in: the bridge detects the begin and end of each application from
 * it, and stores the behaviour-state channel as an {@link Action} trajectory ({@link #toAction()}),
 * so that stored TrajectorySets need no type outside learning-core and ComparatorAction applies.
 *
 * @param behaviour the behaviour's name, e.g. "lift"; not blank
 * @param active    whether the behaviour is being applied at the frame's time
 */
public record BehaviourState(String behaviour, boolean active) implements Serializable {

    /** The Action entry stored for an inactive state. */
    public static final String IDLE = "idle";

    public BehaviourState {
        if (behaviour == null || behaviour.isBlank()) {
            throw new IllegalArgumentException("a BehaviourState needs a behaviour name");
        }
        behaviour = behaviour.strip();
    }

    /** Whether this state shows {@code name} being applied. */
    public boolean applies(String name) {
        return active && behaviour.equals(name);
    }

    /** The stored form: an Action named by the behaviour while it is active, {@value #IDLE} otherwise. */
    public Action toAction() {
        return new Action(active ? behaviour : IDLE);
    }

    @Override
    public String toString() {
        return behaviour + (active ? " active" : " inactive");
    }
}
