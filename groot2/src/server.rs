//! The server thread: a current-thread tokio runtime running the REP socket
//! on the server port and the PUB socket on the next.

use crate::Shared;
use crate::protocol::{BLACKBOARD, REQUEST_HEADER_LEN, Replier};
use bytes::Bytes;
use std::io;
use std::sync::Arc;
use std::sync::atomic::Ordering;
use std::thread::JoinHandle;
use std::time::Duration;
use tokio::sync::oneshot;
use zeromq::{PubSocket, RepSocket, Socket, SocketRecv, SocketSend, ZmqMessage};

/// How long a reply may wait for a client that reads slowly: BT.CPP's
/// send timeout.
const SEND_TIMEOUT: Duration = Duration::from_millis(1000);

/// How long a blackboard request waits for the ticking thread to publish a
/// fresh snapshot before it is answered with the last one.
const BLACKBOARD_WAIT: Duration = Duration::from_millis(200);

/// The running server: dropping it stops the thread.
pub(crate) struct Server {
    stop: Option<oneshot::Sender<()>>,
    thread: Option<JoinHandle<()>>,
}

impl Drop for Server {
    fn drop(&mut self) {
        if let Some(stop) = self.stop.take() {
            let _ = stop.send(());
        }
        if let Some(thread) = self.thread.take() {
            let _ = thread.join();
        }
    }
}

fn zmq_error(e: zeromq::ZmqError) -> io::Error {
    io::Error::other(e.to_string())
}

/// Binds both sockets on `address` and starts serving; returns once both
/// are bound, or with the reason one could not be.
pub(crate) fn start(shared: Arc<Shared>, address: &str, port: u16) -> io::Result<Server> {
    let publisher_port = port.checked_add(1).ok_or_else(|| {
        io::Error::new(
            io::ErrorKind::InvalidInput,
            "the publisher port would be 65536",
        )
    })?;
    let host = if address.contains(':') {
        format!("[{address}]")
    } else {
        address.to_string()
    };
    let (ready_tx, ready_rx) = std::sync::mpsc::channel::<io::Result<()>>();
    let (stop_tx, stop_rx) = oneshot::channel();
    let thread = std::thread::Builder::new()
        .name(format!("groot2-{port}"))
        .spawn(move || {
            let runtime = match tokio::runtime::Builder::new_current_thread()
                .enable_all()
                .build()
            {
                Ok(rt) => rt,
                Err(e) => {
                    let _ = ready_tx.send(Err(e));
                    return;
                }
            };
            runtime.block_on(async move {
                let mut rep = RepSocket::new();
                let mut publisher = PubSocket::new();
                let bound = async {
                    rep.bind(&format!("tcp://{host}:{port}"))
                        .await
                        .map_err(zmq_error)?;
                    publisher
                        .bind(&format!("tcp://{host}:{publisher_port}"))
                        .await
                        .map_err(zmq_error)?;
                    Ok(())
                }
                .await;
                let failed = bound.is_err();
                let _ = ready_tx.send(bound);
                if failed {
                    return;
                }
                serve(rep, shared, stop_rx).await;
                // BT.CPP publishes only when a breakpoint is reached, which
                // never happens here: the socket is bound so that Groot2 can
                // subscribe, and stays silent.
                drop(publisher);
            });
        })?;
    match ready_rx.recv() {
        Ok(Ok(())) => Ok(Server {
            stop: Some(stop_tx),
            thread: Some(thread),
        }),
        Ok(Err(e)) => {
            let _ = thread.join();
            Err(e)
        }
        Err(_) => {
            let _ = thread.join();
            Err(io::Error::other("the Groot2 server thread failed to start"))
        }
    }
}

async fn serve(mut rep: RepSocket, shared: Arc<Shared>, mut stop: oneshot::Receiver<()>) {
    let mut replier = Replier {
        shared,
        read_from: 0,
    };
    loop {
        let request = tokio::select! {
            _ = &mut stop => break,
            request = rep.recv() => request,
        };
        // A peer that sent what is not ZeroMQ, or vanished, is dropped by
        // the socket; the others are served on.
        let Ok(request) = request else { continue };
        let frames = request.into_vec();
        if is_blackboard_request(&frames) {
            fresh_blackboard(&replier.shared).await;
        }
        let reply = replier.reply(&frames);
        let Ok(reply) = ZmqMessage::try_from(reply) else {
            continue;
        };
        // A client gone since its request, or not reading, loses its reply.
        let _ = tokio::time::timeout(SEND_TIMEOUT, rep.send(reply)).await;
    }
    let _ = rep.close().await;
}

fn is_blackboard_request(frames: &[Bytes]) -> bool {
    frames.len() == 2 && frames[0].len() == REQUEST_HEADER_LEN && frames[0][1] == BLACKBOARD
}

/// Asks the ticking thread for a snapshot of the context and waits a
/// little for it: the context belongs to that thread, which serializes it
/// between ticks, in `Publisher::publish_blackboard`.
async fn fresh_blackboard(shared: &Shared) {
    let Some(bb) = &shared.blackboard else { return };
    let before = bb.version.load(Ordering::Acquire);
    bb.wanted.store(true, Ordering::Release);
    let waited = tokio::time::timeout(BLACKBOARD_WAIT, async {
        while bb.version.load(Ordering::Acquire) == before {
            tokio::time::sleep(Duration::from_millis(1)).await;
        }
    });
    let _ = waited.await;
}
