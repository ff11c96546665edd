package macs.ofai.learning.modules.management;

import java.io.Serial;

/**
 * The TLS material of a deployment cannot be used: a key store, trust store, password or deny
 * list is missing, unreadable, open to others, of the wrong kind, or the certificates in it do not
 * fit together. The message names the file and, where the material was named by a config, the
 * parameter. Never carries a password.
 */
public class TlsSetupException extends Exception {
    @Serial
    private static final long serialVersionUID = 1L;

    private final String parameter;

    public TlsSetupException(String parameter, String message) {
        super(message);
        this.parameter = parameter;
    }

    public TlsSetupException(String parameter, String message, Throwable cause) {
        super(message, cause);
        this.parameter = parameter;
    }

    /** The config parameter at fault, or null where the material was not named by a parameter. */
    public String getParameter() {
        return parameter;
    }
}
