package macs.ofai.learning.esgm;

/**
 * The ESGM could not be reached or did not answer in time: connection refused or lost, reply
 * timeout, no such object at the URL, or a naming service without the name. The message names the
 * ESGM's location and what was being done; the cause is the CORBA exception.
 */
public final class EsgmUnavailableException extends Exception {

    public EsgmUnavailableException(String message, Throwable cause) {
        super(message, cause);
    }
}
