package macs.ofai.learning.modules.management;

import java.io.Serial;

/** A config file cannot be read, is invalid, or names what cannot be created; the message names the file and line. */
public class ModuleConfigException extends Exception {
    @Serial
    private static final long serialVersionUID = 1L;

    public ModuleConfigException(String message) {
        super(message);
    }

    public ModuleConfigException(String message, Throwable cause) {
        super(message, cause);
    }
}
