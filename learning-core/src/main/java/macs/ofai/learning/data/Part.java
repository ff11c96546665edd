package macs.ofai.learning.data;

/**
 * Which phase of each trajectory a partitioner or channel extractor works on (spec 3.3.2).
 */
public enum Part {
    /** Data recorded before the application of the behaviour began. */
    PRE,
    /** Data from the begin of the application to the end of the trajectory. */
    POST,
    /** Data recorded while the behaviour was applied. */
    DURING,
    /** The whole trajectory. */
    COMPLETE;

    /** The selected phase of {@code t}. */
    public <T> GenericTrajectory<T> select(GenericTrajectory<T> t) {
        return switch (this) {
            case PRE -> t.getPreApplicationTrajectory();
            case POST -> t.getPostApplicationTrajectory();
            case DURING -> t.getApplicationTrajectory();
            case COMPLETE -> t;
        };
    }

    /**
     * Parses a config value ("POST", " post "), naming the parameter in the error.
     *
     * @throws IllegalArgumentException for anything but the four names
     */
    public static Part parse(String value, String parameter) {
        String v = value == null ? "" : value.strip();
        for (Part p : values()) {
            if (p.name().equalsIgnoreCase(v)) {
                return p;
            }
        }
        throw new IllegalArgumentException("parameter " + parameter + ": '" + v
                + "' is not one of PRE, POST, DURING, COMPLETE");
    }
}
