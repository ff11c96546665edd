package macs.ofai.learning.data.types;

import java.io.Serializable;

/**
 * An action entry: the name of the behaviour (or behaviour state) active at a time, e.g. "lift",
 * "idle". Compared by equality ({@link macs.ofai.learning.comparison.ComparatorAction}).
 *
 * @param name the action's name, not blank, without leading or trailing white space
 */
public record Action(String name) implements Serializable {

    public Action {
        if (name == null || name.isBlank()) {
            throw new IllegalArgumentException("an Action needs a name");
        }
        name = name.strip();
    }

    /** Parses the form {@link #toString()} writes: the name itself. */
    public static Action parse(String s) {
        return new Action(s);
    }

    @Override
    public String toString() {
        return name;
    }
}
