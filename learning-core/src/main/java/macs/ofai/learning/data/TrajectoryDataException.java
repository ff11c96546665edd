package macs.ofai.learning.data;

/**
 * Data that breaks the rules of a trajectory: a stamp that does not increase, a NaN, a datum of the
 * wrong type, members of a set that disagree on the application.
 */
public class TrajectoryDataException extends IllegalArgumentException {
    private static final long serialVersionUID = 1L;

    public TrajectoryDataException(String message) {
        super(message);
    }

    public TrajectoryDataException(String message, Throwable cause) {
        super(message, cause);
    }
}
