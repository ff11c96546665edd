package macs.ofai.learning.modules.management;

import java.io.Serial;

/**
 * Making or revoking a deployment's certificates failed: a folder or file cannot be written, a
 * host name or address is malformed, keytool failed (its own output is in the message; it never
 * holds a password, which keytool reads from its environment), or what the command would replace
 * was not named for replacement. The message names the path.
 */
public class CertificatesException extends Exception {
    @Serial
    private static final long serialVersionUID = 1L;

    public CertificatesException(String message) {
        super(message);
    }

    public CertificatesException(String message, Throwable cause) {
        super(message, cause);
    }
}
