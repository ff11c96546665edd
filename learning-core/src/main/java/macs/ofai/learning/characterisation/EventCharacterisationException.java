package macs.ofai.learning.characterisation;

import java.io.Serial;

/**
 * Input an event characteriser cannot describe: a Partitioner that names a TrajectorySet the
 * ApplicationSpace does not hold, a channel whose data type changes between TrajectorySets, a
 * value that is not finite, a TrajectorySet that lacks an input channel of a trained network.
 * The message names the ApplicationSpace, TrajectorySet, channel or parameter concerned.
 */
public class EventCharacterisationException extends IllegalArgumentException {
    @Serial
    private static final long serialVersionUID = 1L;

    public EventCharacterisationException(String message) {
        super(message);
    }
}
