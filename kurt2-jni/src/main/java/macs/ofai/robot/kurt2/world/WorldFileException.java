package macs.ofai.robot.kurt2.world;

import java.io.Serial;

/** A world file that cannot be read: the message names the file and line and what is wrong there. */
public final class WorldFileException extends IllegalArgumentException {
    @Serial
    private static final long serialVersionUID = 1L;

    /** Line {@code line} of {@code source} is wrong: {@code problem}. */
    public WorldFileException(String source, int line, String problem) {
        super(source + ":" + line + ": " + problem);
    }

    /** {@code source} is wrong as a whole (or cannot be read): {@code problem}. */
    public WorldFileException(String source, String problem, Throwable cause) {
        super(source + ": " + problem, cause);
    }
}
