//! An enemy's AI in a one-dimensional arena: attack when the player is near,
//! retreat when health is low, patrol otherwise. `cargo run --example game_ai`
//! plays a scripted fight of 380 frames (19 s) and prints one line per event.
//!
//! The attack runs over several frames: a wind-up, then the strike. When a
//! hit drops the enemy's health in the middle of a wind-up, the reactive
//! fallback preempts the attack for the retreat: the attack is halted, its
//! `#[on_halted]` hook cancels the swing, and that strike never lands.
//! `tests/game_ai.rs` replays the fight and checks exactly that.

use bt::{Clock, ManualClock, Status, bt};
use core::time::Duration;

/// One frame of the simulation (20 frames a second).
const FRAME: Duration = Duration::from_millis(50);
/// The length of the example's fight.
pub(crate) const FRAMES: u32 = 380;
/// Both fighters hit at this distance or closer.
pub(crate) const REACH: i32 = 2;
/// Frames of wind-up; the strike lands on the frame after.
const WINDUP: u32 = 5;
const STRIKE: u32 = 12;
/// The player's hit, and its counter-hit on a winding-up enemy.
const HIT: u32 = 8;
const COUNTER: u32 = 2 * HIT;
/// Below this health the enemy runs, and it keeps running until it has
/// healed back to `HEALED`: turning back at 35 would put it one hit away
/// from fleeing again.
pub(crate) const FLEE_BELOW: u32 = 35;
const HEALED: u32 = 70;
/// The patrol's two waypoints.
pub(crate) const PATROL: [i32; 2] = [10, 30];
/// The player's home, far from the patrol, where the player heals.
const HOME: i32 = 55;

/// What happened, for the timeline and the test.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub(crate) enum Event {
    PlayerHunts,
    PlayerGoesHome,
    WindUp,
    Strike,
    AttackCancelled,
    PlayerHits(u32),
    Flee,
    Healed,
    LooksAround(i32),
}

/// One timeline line: the event and the state right after it.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub(crate) struct Note {
    pub(crate) frame: u32,
    pub(crate) enemy_x: i32,
    pub(crate) health: u32,
    pub(crate) player_x: i32,
    pub(crate) player_hp: u32,
    pub(crate) event: Event,
}

/// The arena: the context the enemy's tree runs on.
pub(crate) struct Fight {
    clock: ManualClock,
    pub(crate) frame: u32,
    pub(crate) player_x: i32,
    pub(crate) player_hp: u32,
    pub(crate) enemy_x: i32,
    pub(crate) health: u32,
    /// Frames of wind-up done, while an attack is in progress.
    pub(crate) windup: Option<u32>,
    pub(crate) fleeing: bool,
    waypoint: usize,
    pub(crate) log: Vec<Note>,
}

impl Clock for Fight {
    fn now(&self) -> Duration {
        self.clock.now()
    }
}

impl Fight {
    pub(crate) fn new() -> Self {
        Fight {
            clock: ManualClock::new(),
            frame: 0,
            player_x: HOME,
            player_hp: 100,
            enemy_x: 20,
            health: 100,
            windup: None,
            fleeing: false,
            waypoint: 1,
            log: Vec::new(),
        }
    }

    fn note(&mut self, event: Event) {
        let (frame, enemy_x, health) = (self.frame, self.enemy_x, self.health);
        let (player_x, player_hp) = (self.player_x, self.player_hp);
        self.log.push(Note {
            frame,
            enemy_x,
            health,
            player_x,
            player_hp,
            event,
        });
    }

    pub(crate) fn distance(&self) -> i32 {
        (self.player_x - self.enemy_x).abs()
    }

    pub(crate) fn wounded(&self) -> bool {
        self.health < FLEE_BELOW || self.fleeing && self.health < HEALED
    }

    /// Wind-up frames return `Running`; the strike lands on the frame after.
    fn attack(&mut self) -> Status {
        match self.windup {
            None => {
                self.windup = Some(1);
                self.note(Event::WindUp);
                Status::Running
            }
            Some(n) if n < WINDUP => {
                self.windup = Some(n + 1);
                Status::Running
            }
            Some(_) => {
                self.windup = None;
                self.player_hp = self.player_hp.saturating_sub(STRIKE);
                self.note(Event::Strike);
                Status::Success
            }
        }
    }

    fn cancel_attack(&mut self) {
        self.windup = None;
        self.note(Event::AttackCancelled);
    }

    /// Runs for the arena's edge, and heals only well out of reach.
    fn flee(&mut self) -> Status {
        if !self.fleeing {
            self.fleeing = true;
            self.note(Event::Flee);
        }
        let away = (self.enemy_x - self.player_x).signum();
        self.enemy_x = (self.enemy_x + if away == 0 { -1 } else { away }).clamp(0, HOME);
        if self.distance() > 2 * REACH {
            self.health += 1;
        }
        Status::Running
    }

    fn stop_fleeing(&mut self) {
        self.fleeing = false;
        self.note(Event::Healed);
    }

    fn walk(&mut self) -> Status {
        let target = PATROL[self.waypoint];
        self.enemy_x += (target - self.enemy_x).signum();
        if self.enemy_x != target {
            return Status::Running;
        }
        self.waypoint ^= 1;
        self.note(Event::LooksAround(target));
        Status::Success
    }

    /// The scripted player: waits at home, hunts the enemy, goes home to
    /// heal, comes back. It hunts at half the enemy's speed, so a fleeing
    /// enemy gets away, and hits every fifth frame when in reach.
    fn player_turn(&mut self) {
        let hunting = matches!(self.frame, 40..170 | 230..310);
        match self.frame {
            40 | 230 => self.note(Event::PlayerHunts),
            170 | 310 => self.note(Event::PlayerGoesHome),
            _ => {}
        }
        let goal = if hunting { self.enemy_x } else { HOME };
        let stride = !hunting || self.frame.is_multiple_of(2);
        if stride && (self.player_x - goal).abs() > i32::from(hunting) {
            self.player_x += (goal - self.player_x).signum();
        }
        if self.player_x == HOME {
            self.player_hp = 100;
        }
        if hunting && self.distance() <= REACH && self.frame.is_multiple_of(5) {
            // A wind-up opens the enemy's guard.
            let damage = if self.windup.is_some() { COUNTER } else { HIT };
            self.health = self.health.saturating_sub(damage);
            self.note(Event::PlayerHits(damage));
        }
    }

    /// The world's half of a frame: the clock moves and the player acts.
    pub(crate) fn begin_frame(&mut self) {
        self.frame += 1;
        self.clock.advance(FRAME);
        self.player_turn();
    }

    /// One frame: the world moves, then the enemy decides.
    pub(crate) fn step(&mut self, enemy: &mut Enemy) -> Status {
        self.begin_frame();
        enemy.tick(self)
    }
}

// On the frame a retreat begins, the reactive fallback ticks `retreat`
// first and halts `attack` after it (semantics RFB-1), so the timeline
// shows the enemy's first step back before the cancelled swing.
bt! {
    /// Retreat preempts attack, which preempts patrol: a reactive fallback
    /// re-checks each branch from the first on every frame.
    pub(crate) tree Enemy(e: Fight) {
        reactive_fallback {
            "retreat": reactive_sequence {
                condition(e.wounded())
                // Halted when the condition fails: the enemy has healed.
                #[on_halted(e.stop_fleeing())]
                "flee": action(e.flee())
            }
            "attack": reactive_sequence {
                condition(e.distance() <= REACH)
                "swing": sequence {
                    #[on_halted(e.cancel_attack())]
                    "wind-up, strike": action(e.attack())
                    "recover": sleep(400ms)
                }
            }
            "patrol": sequence {
                "walk": action(e.walk())
                "look around": sleep(500ms)
            }
        }
    }
}

#[allow(dead_code)] // tests/game_ai.rs runs the fight, not `main`
fn main() {
    println!("{}", bt::render::text(Enemy::NODES));
    println!("frame  time   enemy x  health  player x  hp  event");
    let mut fight = Fight::new();
    let mut enemy = Enemy::new();
    let mut printed = 0;
    for _ in 0..FRAMES {
        fight.step(&mut enemy);
        for n in &fight.log[printed..] {
            let what = match n.event {
                Event::PlayerHunts => "player comes hunting".to_string(),
                Event::PlayerGoesHome => "player goes home to heal".to_string(),
                Event::WindUp => "enemy winds up".to_string(),
                Event::Strike => format!("enemy strikes for {STRIKE}"),
                Event::AttackCancelled => "  attack halted: swing cancelled".to_string(),
                Event::PlayerHits(COUNTER) => format!("player counter-hits for {COUNTER}"),
                Event::PlayerHits(damage) => format!("player hits for {damage}"),
                Event::Flee => "enemy retreats".to_string(),
                Event::Healed => "enemy has healed, stops retreating".to_string(),
                Event::LooksAround(x) => format!("enemy reaches waypoint {x}, looks around"),
            };
            let t = (FRAME * n.frame).as_secs_f64();
            println!(
                "{:>5}  {t:>5.2}s {:>7}  {:>6}  {:>8}  {:>3}  {what}",
                n.frame, n.enemy_x, n.health, n.player_x, n.player_hp
            );
        }
        printed = fight.log.len();
    }
}
