package macs.ofai.learning.io;

import java.io.IOException;
import java.io.Serial;
import java.nio.file.Path;

/**
 * A failure to store or read a data structure: malformed or refused input, a missing folder, an
 * I/O error. The message starts with the file (and the line, where known), so that a user can
 * find the fault: {@code /data/demo/Action A/ts00/Channel A/trajectory.xml:12: time stamp 40
 * repeats the previous stamp}.
 */
public class StorageException extends IOException {
    @Serial
    private static final long serialVersionUID = 1L;

    private final String file;
    private final int line;

    /**
     * @param file    the file or folder concerned (null where none)
     * @param line    the line in {@code file}, or -1 where unknown
     * @param message what is wrong
     */
    public StorageException(String file, int line, String message) {
        this(file, line, message, null);
    }

    public StorageException(String file, int line, String message, Throwable cause) {
        super(format(file, line, message), cause);
        this.file = file;
        this.line = line;
    }

    public StorageException(Path file, String message) {
        this(file == null ? null : file.toString(), -1, message, null);
    }

    public StorageException(Path file, String message, Throwable cause) {
        this(file == null ? null : file.toString(), -1, message, cause);
    }

    private static String format(String file, int line, String message) {
        if (file == null) {
            return message;
        }
        return line > 0 ? file + ":" + line + ": " + message : file + ": " + message;
    }

    /** The file or folder concerned, or null. */
    public String getFile() {
        return file;
    }

    /** The line in {@link #getFile()}, or -1 where unknown. */
    public int getLine() {
        return line;
    }
}
