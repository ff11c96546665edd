package macs.ofai.learning.esgm;

/**
 * The ESGM could not be reached or did not answer in time: connection refused or lost, reply
 * timeout, no such object at the URL, or a naming service without the name. The message names the
 * ESGM's location and what was being done ({@code ESGM <location>: <reason>}); {@link #reason()} is
 * what went wrong alone, for a report that names the location itself. The cause is the CORBA
 * exception.
 */
public final class EsgmUnavailableException extends Exception {
    private static final long serialVersionUID = 1L;
    private final String reason;

    /**
     * @param location where the ESGM was looked for
     * @param reason   what was being done and what went wrong
     */
    public EsgmUnavailableException(String location, String reason, Throwable cause) {
        super("ESGM " + location + ": " + reason, cause);
        this.reason = reason;
    }

    /** What went wrong, without the location. */
    public String reason() {
        return reason;
    }
}
